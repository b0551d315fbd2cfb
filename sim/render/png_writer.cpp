#include "sim/render/png_writer.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace vine::render {

namespace {

struct PngError {
  char message[256] = "unknown libpng error";
};

[[noreturn]] void onPngError(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(err->message, sizeof err->message, "%s", msg);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp; this function holds no C++ object with a
// destructor between setjmp and the jump, so the jump skips nothing.
bool encode(std::FILE* fp, const Image& image, int level, PngError& err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, onPngWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  png_set_compression_level(png, level);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width_px), static_cast<png_uint_32>(image.height_px), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(image.width_px) * 3;
  for (int y = 0; y < image.height_px; ++y) {
    png_write_row(png, image.rgb.data() + static_cast<std::size_t>(y) * stride);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void checkWritablePath(const std::filesystem::path& file) {
  if (file.empty()) throw std::invalid_argument("output path is empty");
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw std::invalid_argument("cannot write '" + file.string() + "': directory '" + dir.string() +
                                "' does not exist");
  }
  if (std::filesystem::is_directory(file, ec)) {
    throw std::invalid_argument("cannot write '" + file.string() + "': it is a directory");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw std::invalid_argument("cannot write '" + file.string() + "': directory '" + dir.string() +
                                "' is not writable (" + std::strerror(errno) + ")");
  }
}

void writePng(const std::filesystem::path& file, const Image& image, int zlib_level) {
  if (zlib_level < 0 || zlib_level > 9) {
    throw std::invalid_argument("png: compression level " + std::to_string(zlib_level) + " is outside 0..9");
  }
  if (image.width_px < 1 || image.height_px < 1 ||
      image.rgb.size() != static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px) * 3) {
    throw std::invalid_argument("png: image is empty or its buffer does not match its size");
  }
  // Written under a temporary name and renamed, so that a render killed at
  // any moment leaves each frame whole or absent, never half a PNG.
  std::filesystem::path part = file;
  part += ".part";
  std::unique_ptr<std::FILE, FileCloser> fp(std::fopen(part.c_str(), "wb"));
  if (!fp) {
    throw std::invalid_argument("cannot write '" + file.string() + "': " + std::strerror(errno));
  }
  PngError err;
  if (!encode(fp.get(), image, zlib_level, err)) {
    throw std::runtime_error("png: writing '" + file.string() + "' failed: " + err.message);
  }
  std::FILE* raw = fp.release();
  if (std::fclose(raw) != 0) {
    throw std::runtime_error("png: closing '" + file.string() + "' failed: " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(part, file, ec);
  if (ec) throw std::runtime_error("png: renaming '" + part.string() + "' failed: " + ec.message());
}

Image readPng(const std::filesystem::path& file) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&img, file.c_str()) == 0) {
    throw std::invalid_argument("cannot read PNG '" + file.string() + "': " + img.message);
  }
  img.format = PNG_FORMAT_RGB;
  Image out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr) == 0) {
    const std::string msg = img.message;
    png_image_free(&img);
    throw std::runtime_error("png: decoding '" + file.string() + "' failed: " + msg);
  }
  return out;
}

AsyncPngWriter::AsyncPngWriter(int zlib_level, std::size_t max_queued)
    : level_(zlib_level), max_queued_(max_queued) {
  if (zlib_level < 0 || zlib_level > 9) throw std::invalid_argument("png: compression level outside 0..9");
  if (max_queued == 0) throw std::invalid_argument("png writer: queue length must be >= 1");
  worker_ = std::thread([this] { run(); });
}

AsyncPngWriter::~AsyncPngWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  work_ready_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void AsyncPngWriter::submit(std::filesystem::path file, Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  space_ready_.wait(lock, [&] { return queue_.size() < max_queued_ || error_ || closing_; });
  if (error_) std::rethrow_exception(error_);
  if (closing_) throw std::logic_error("png writer: submit after finish");
  queue_.emplace_back(std::move(file), std::move(image));
  lock.unlock();
  work_ready_.notify_one();
}

void AsyncPngWriter::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  work_ready_.notify_all();
  if (worker_.joinable()) worker_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

std::size_t AsyncPngWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void AsyncPngWriter::run() {
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    work_ready_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;  // closing and drained
    auto job = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    space_ready_.notify_one();
    try {
      writePng(job.first, job.second, level_);
      lock.lock();
      ++written_;
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      queue_.clear();  // the sequence is broken; stop writing and tell the producer
      lock.unlock();
      space_ready_.notify_all();
    }
  }
}

}  // namespace vine::render
