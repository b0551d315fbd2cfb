#include "sim/render/figure.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "sim/render/bitmap_font.h"

namespace vine::render {

PanelLayout panelLayout(std::size_t count, int cell_w, int cell_h, int columns, bool wide_first, double wide_aspect,
                        int gap_px) {
  if (count == 0) throw std::invalid_argument("panel figure: no panels");
  if (cell_w < 1 || cell_h < 1 || columns < 1 || gap_px < 0 || !(wide_aspect > 0.0)) {
    throw std::invalid_argument("panel figure: cell size, columns and aspect must be positive");
  }
  PanelLayout layout;
  const std::size_t grid = wide_first ? count - 1 : count;
  const int cols = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(columns), std::max<std::size_t>(grid, 1)));
  layout.width_px = cols * cell_w + (cols + 1) * gap_px;
  int y = gap_px;
  if (wide_first) {
    const int w = layout.width_px - 2 * gap_px;
    const int h = std::max(1, static_cast<int>(std::lround(w / wide_aspect)));
    layout.cells.push_back({gap_px, y, w, h});
    y += h + gap_px;
  }
  for (std::size_t i = 0; i < grid; ++i) {
    const int col = static_cast<int>(i % static_cast<std::size_t>(cols));
    const int row = static_cast<int>(i / static_cast<std::size_t>(cols));
    layout.cells.push_back({gap_px + col * (cell_w + gap_px), y + row * (cell_h + gap_px), cell_w, cell_h});
  }
  const int rows = grid == 0 ? 0 : static_cast<int>((grid + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  layout.height_px = y + rows * (cell_h + gap_px);
  return layout;
}

void drawLabel(Image& image, const std::string& text) {
  if (text.empty() || image.width_px == 0 || image.height_px == 0) return;
  const int scale = std::max(2, image.height_px / 360);
  const int margin = 3 * scale;
  const int box_w = std::min(image.width_px, 2 * margin + static_cast<int>(text.size()) * (kGlyphWidth + 1) * scale);
  const int box_h = std::min(image.height_px, 2 * margin + kGlyphHeight * scale);
  for (int y = 0; y < box_h; ++y) {
    for (int x = 0; x < box_w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(p[c] / 4);
    }
  }
  drawText(image, margin, margin, text, scale, Rgb{1.0, 1.0, 1.0});
}

Image composePanels(const PanelLayout& layout, const std::vector<Image>& images, const std::vector<std::string>& labels) {
  if (images.size() != layout.cells.size() || labels.size() != layout.cells.size()) {
    throw std::invalid_argument("panel figure: one image and one label per cell");
  }
  Image out(layout.width_px, layout.height_px);
  std::fill(out.rgb.begin(), out.rgb.end(), std::uint8_t{255});
  for (std::size_t i = 0; i < images.size(); ++i) {
    const PanelCell& c = layout.cells[i];
    Image panel = images[i];
    if (panel.width_px != c.w || panel.height_px != c.h) {
      throw std::invalid_argument("panel figure: panel " + std::to_string(i) + " is " + std::to_string(panel.width_px) +
                                  "x" + std::to_string(panel.height_px) + ", its cell " + std::to_string(c.w) + "x" +
                                  std::to_string(c.h));
    }
    drawLabel(panel, labels[i]);
    for (int y = 0; y < c.h; ++y) {
      std::memcpy(out.pixel(c.x, c.y + y), panel.pixel(0, y), static_cast<std::size_t>(c.w) * 3);
    }
  }
  return out;
}

std::string panelLetter(std::size_t index) {
  std::string letters;
  std::size_t n = index + 1;
  while (n > 0) {
    --n;
    letters.insert(letters.begin(), static_cast<char>('a' + n % 26));
    n /= 26;
  }
  return "(" + letters + ")";
}

}  // namespace vine::render
