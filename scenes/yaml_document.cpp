// The only translation unit that includes yaml-cpp (see yaml_document.h).
//
// The Node tree is built from yaml-cpp's parser events (YAML::EventHandler)
// in one pass, rather than through YAML::Load / LoadAll and YAML::Node:
//  * yaml-cpp 0.7 never returns from LoadAll on a document that starts with a
//    token it cannot place (a stray ',', yaml-cpp issue 1040, found by
//    tests/fuzz): the parser hands out the same empty document at the same
//    place again and again. Documents are read one at a time here, at most
//    two, and a second one that starts where the first did is reported as
//    the syntax error it is;
//  * aliases are expanded into copies, and the copies are counted, so that a
//    small file of nested aliases cannot make a tree too big for memory.
#include "scenes/yaml_document.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "scenes/text_file.h"

namespace vine::scenes {

namespace {

// The most nodes one file may expand to, aliases copied out: 300x the
// biggest shipped file (the RoboSoft scene, about 300), far below what would
// exhaust memory or time.
constexpr std::size_t kMaxNodes = 100000;

std::size_t countNodes(const Node& n) {
  std::size_t count = 1;
  for (const Node& item : n.items) count += countNodes(item);
  for (const MapEntry& e : n.entries) count += 1 + countNodes(e.value);
  return count;
}

class TreeBuilder final : public YAML::EventHandler {
 public:
  TreeBuilder(std::string file, Diagnostics& diags) : file_(std::move(file)), diags_(diags) {}

  std::vector<YAML::Mark> document_starts;  // one per document begun
  std::optional<Node> root;                 // the first document
  bool too_big = false;

  void OnDocumentStart(const YAML::Mark& mark) override { document_starts.push_back(mark); }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Node n;
    n.mark = toMark(mark);
    emit(std::move(n), anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {  // yaml-cpp reports unknown anchors itself; kept defensive
      OnNull(mark, YAML::NullAnchor);
      return;
    }
    nodes_ += it->second.second;
    if (nodes_ > kMaxNodes) too_big = true;
    if (too_big) return;
    emit(Node(it->second.first), YAML::NullAnchor);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Node n;
    n.kind = Node::Kind::Scalar;
    n.mark = toMark(mark);
    n.text = value;
    // "?" is the non-specific tag of a plain scalar; quoted scalars get "!"
    // and explicitly tagged ones their tag: none of those is a number.
    n.quoted = tag != "?";
    emit(std::move(n), anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(Node::Kind::Sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(Node::Kind::Map, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    Node node;
    YAML::anchor_t anchor = YAML::NullAnchor;
    std::optional<Node> key;  // Map: a key read, waiting for its value
  };

  // yaml-cpp counts from 0 and uses -1 for "no position" (an implicit null
  // value); such nodes take the position of their key or container.
  SourceMark toMark(const YAML::Mark& m) const {
    if (m.line < 0 || m.column < 0) return {};
    return SourceMark{file_, m.line + 1, m.column + 1};
  }
  SourceMark fallback() const {
    if (stack_.empty()) return SourceMark{file_, 1, 1};
    const Frame& top = stack_.back();
    return top.key ? top.key->mark : top.node.mark;
  }

  void open(Node::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    Frame f;
    f.node.kind = kind;
    f.node.mark = toMark(mark);
    if (f.node.mark.file.empty()) f.node.mark = fallback();
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }
  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    emit(std::move(f.node), f.anchor);
  }

  void emit(Node n, YAML::anchor_t anchor) {
    if (document_starts.size() > 1 || too_big) return;  // only the first document is kept
    if (n.mark.file.empty()) n.mark = fallback();
    if (++nodes_ > kMaxNodes) {
      too_big = true;
      return;
    }
    if (anchor != YAML::NullAnchor) anchors_[anchor] = {n, countNodes(n)};
    if (stack_.empty()) {
      root = std::move(n);
      return;
    }
    Frame& top = stack_.back();
    if (top.node.isSequence()) {
      top.node.items.push_back(std::move(n));
      return;
    }
    if (!top.key) {
      top.key = std::move(n);
      return;
    }
    Node key = std::move(*top.key);
    top.key.reset();
    if (!key.isScalar()) {
      diags_.error(key.mark, "mapping keys must be plain names");
      return;
    }
    if (top.node.find(key.text) != nullptr) {
      diags_.error(key.mark, "duplicate key '" + key.text + "'");
      return;
    }
    top.node.entries.push_back(MapEntry{key.text, key.mark, std::move(n)});
  }

  std::string file_;
  Diagnostics& diags_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, std::pair<Node, std::size_t>> anchors_;  // anchored node and its size
  std::size_t nodes_ = 0;
};

}  // namespace

LoadResult<Node> parseYamlText(const std::string& name, const std::string& text) {
  std::vector<Diagnostic> problems = checkText(name, text);
  if (!problems.empty()) return LoadResult<Node>::failure(std::move(problems));
  Diagnostics diags;
  TreeBuilder builder(name, diags);
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (builder.document_starts.size() < 2 && parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::Exception& e) {
    return LoadResult<Node>::failure(
        {Diagnostic{name, e.mark.line + 1, e.mark.column + 1, "YAML syntax: " + e.msg}});
  }
  const std::vector<YAML::Mark>& starts = builder.document_starts;
  if (starts.size() == 2 && starts[0].pos == starts[1].pos) {
    const std::size_t at = static_cast<std::size_t>(starts[1].pos);
    return LoadResult<Node>::failure(
        {Diagnostic{name, starts[1].line + 1, starts[1].column + 1,
                    "YAML syntax: unexpected '" + (at < text.size() ? text.substr(at, 1) : std::string()) + "'"}});
  }
  if (builder.too_big) {
    return LoadResult<Node>::failure({Diagnostic{
        name, 1, 1, "file expands to more than " + std::to_string(kMaxNodes) + " YAML nodes (nested aliases?)"}});
  }
  if (!builder.root || builder.root->isNull()) {
    return LoadResult<Node>::failure({Diagnostic{name, 1, 1, "file has no YAML content"}});
  }
  if (starts.size() > 1) {
    return LoadResult<Node>::failure(
        {Diagnostic{name, starts[1].line + 1, starts[1].column + 1, "only one YAML document per file"}});
  }
  if (!diags.empty()) return LoadResult<Node>::failure(diags.take());
  return LoadResult<Node>::success(std::move(*builder.root));
}

LoadResult<Node> parseYamlFile(const std::string& path) {
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) return LoadResult<Node>::failure(std::move(text.diagnostics));
  return parseYamlText(path, *text.value);
}


namespace {

void emitNode(YAML::Emitter& out, const Node& n) {
  switch (n.kind) {
    case Node::Kind::Null: out << YAML::Null; break;
    case Node::Kind::Scalar:
      if (n.quoted) out << YAML::DoubleQuoted;
      out << n.text;
      break;
    case Node::Kind::Sequence: {
      // Lists of scalars (positions, angles) stay on one line, as the shipped files write them.
      const bool flat = std::all_of(n.items.begin(), n.items.end(), [](const Node& i) { return i.isScalar(); });
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const Node& i : n.items) emitNode(out, i);
      out << YAML::EndSeq;
      break;
    }
    case Node::Kind::Map:
      out << YAML::BeginMap;
      for (const MapEntry& e : n.entries) {
        out << YAML::Key << e.key << YAML::Value;
        emitNode(out, e.value);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

std::string emitYaml(const Node& root) {
  YAML::Emitter out;
  emitNode(out, root);
  return std::string(out.c_str()) + "\n";
}

}  // namespace vine::scenes
