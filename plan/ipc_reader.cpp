#include "plan/ipc_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <map>
#include <string_view>
#include <vector>

#include "plan/check.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

struct Token {
  std::string_view text;
  size_t offset;
};

struct Line {
  std::vector<Token> tokens;
  size_t offset;
};

std::vector<Token> split_words(std::string_view text, size_t base) {
  std::vector<Token> tokens;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
    size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r') ++i;
    if (i > start) tokens.push_back(Token{text.substr(start, i - start), base + start});
  }
  return tokens;
}

class IpcReader {
 public:
  explicit IpcReader(uint32_t file) : file_(file) {}

  Plan read() {
    std::vector<Line> lines = plan_lines();
    size_t k = 0;
    for (; k < lines.size() && lines[k].tokens.front().text != "root"; ++k) add_action(lines[k]);
    if (k == lines.size()) fail(end_offset_, "expected a line 'root <ids>' before '<=='");
    const Line& root_line = lines[k++];
    std::vector<std::pair<const Line*, size_t>> compounds;  // line, index of "->"
    for (; k < lines.size(); ++k) compounds.emplace_back(&lines[k], arrow_of(lines[k]));
    for (const auto& [line, arrow] : compounds) add_compound_node(*line, arrow);
    for (const auto& [line, arrow] : compounds) link_children(*line, arrow);
    std::vector<int> roots;
    for (size_t r = 1; r < root_line.tokens.size(); ++r) {
      int node = node_of(root_line.tokens[r]);
      if (plan_.tree[node].parent != -1)
        fail(root_line.tokens[r].offset, fmt::format("root {} is also a child of task {}",
                                                     root_line.tokens[r].text, plan_.tree[node].parent));
      roots.push_back(node);
    }
    check_plan(plan_);  // e.g. a task that is its own ancestor
    order_compounds_from(roots);
    return std::move(plan_);
  }

 private:
  [[noreturn]] void fail(size_t offset, const std::string& message) const {
    throw Error(message, SourceManager::global().locate(file_, offset));
  }

  // The non-blank lines between "==>" and "<==".
  std::vector<Line> plan_lines() {
    std::string_view text = SourceManager::global().file(file_).text;
    std::vector<Line> lines;
    bool inside = false;
    bool closed = false;
    size_t start = 0;
    while (start < text.size() && !closed) {
      size_t end = std::min(text.find('\n', start), text.size());
      Line line{split_words(text.substr(start, end - start), start), start};
      if (!line.tokens.empty()) {
        std::string_view first = line.tokens.front().text;
        if (!inside && first == "==>") {
          inside = true;
        } else if (inside && first == "<==") {
          closed = true;
          end_offset_ = start;
        } else if (inside) {
          lines.push_back(std::move(line));
        }
      }
      start = end + 1;
    }
    if (!inside) fail(0, "expected an IPC plan starting with a line '==>'");
    if (!closed) fail(text.size(), "expected the line '<==' that ends the IPC plan");
    return lines;
  }

  int parse_id(const Token& token) const {
    int value = -1;
    const char* end = token.text.data() + token.text.size();
    auto [ptr, ec] = std::from_chars(token.text.data(), end, value);
    if (ec != std::errc{} || ptr != end || value < 0)
      fail(token.offset, fmt::format("expected a task id (a non-negative integer), found '{}'", token.text));
    return value;
  }

  int new_node(const Token& id_token, TaskNode node) {
    int id = parse_id(id_token);
    auto [it, fresh] = node_by_id_.try_emplace(id, static_cast<int>(plan_.tree.size()));
    if (!fresh) fail(id_token.offset, fmt::format("task id {} is used twice", id));
    plan_.tree.push_back(std::move(node));
    return it->second;
  }

  int node_of(const Token& id_token) const {
    int id = parse_id(id_token);
    auto it = node_by_id_.find(id);
    if (it == node_by_id_.end()) fail(id_token.offset, fmt::format("task id {} is not defined", id));
    return it->second;
  }

  void add_action(const Line& line) {
    if (line.tokens.size() < 2)
      fail(line.offset, "expected '<id> <action name> <args>' (or the 'root' line)");
    Action action;
    action.name = std::string(line.tokens[1].text);
    for (size_t i = 2; i < line.tokens.size(); ++i) action.args.emplace_back(line.tokens[i].text);
    TaskNode node{action.name, action.args, "", -1, {}, static_cast<int>(plan_.actions.size())};
    action.task = new_node(line.tokens[0], std::move(node));
    plan_.actions.push_back(std::move(action));
  }

  size_t arrow_of(const Line& line) const {
    for (size_t i = 0; i < line.tokens.size(); ++i)
      if (line.tokens[i].text == "->") {
        if (i < 2 || i + 1 >= line.tokens.size())
          fail(line.tokens[i].offset, "expected '<id> <task> <args> -> <method> <child ids>'");
        return i;
      }
    fail(line.offset, "expected '<id> <task> <args> -> <method> <child ids>': no '->' on this line");
  }

  void add_compound_node(const Line& line, size_t arrow) {
    TaskNode node;
    node.name = std::string(line.tokens[1].text);
    for (size_t i = 2; i < arrow; ++i) node.args.emplace_back(line.tokens[i].text);
    node.method = std::string(line.tokens[arrow + 1].text);
    new_node(line.tokens[0], std::move(node));
  }

  void link_children(const Line& line, size_t arrow) {
    int parent = node_of(line.tokens[0]);
    for (size_t i = arrow + 2; i < line.tokens.size(); ++i) {
      int child = node_of(line.tokens[i]);
      if (plan_.tree[child].parent != -1 || child == parent)
        fail(line.tokens[i].offset, fmt::format("task {} already has a parent", line.tokens[i].text));
      plan_.tree[child].parent = parent;
      plan_.tree[parent].children.push_back(child);
    }
  }

  // The model orders root tasks by tree index, so the compound tasks are renumbered in
  // depth-first order from the roots as the root line lists them (unreachable ones last).
  // Action nodes keep their indices 0..n-1.
  void order_compounds_from(const std::vector<int>& roots) {
    const auto first_compound = static_cast<int>(plan_.actions.size());
    std::vector<int> order;
    std::vector<bool> placed(plan_.tree.size(), false);
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
      int node = stack.back();
      stack.pop_back();
      if (node < first_compound || placed[node]) continue;
      placed[node] = true;
      order.push_back(node);
      const auto& children = plan_.tree[node].children;
      stack.insert(stack.end(), children.rbegin(), children.rend());
    }
    for (auto node = first_compound; node < static_cast<int>(plan_.tree.size()); ++node)
      if (!placed[node]) order.push_back(node);
    std::vector<int> new_index(plan_.tree.size());
    for (int node = 0; node < first_compound; ++node) new_index[node] = node;
    for (size_t k = 0; k < order.size(); ++k) new_index[order[k]] = first_compound + static_cast<int>(k);
    std::vector<TaskNode> tree(plan_.tree.size());
    for (size_t node = 0; node < plan_.tree.size(); ++node) {
      TaskNode moved = std::move(plan_.tree[node]);
      if (moved.parent >= 0) moved.parent = new_index[moved.parent];
      for (int& child : moved.children) child = new_index[child];
      tree[new_index[node]] = std::move(moved);
    }
    plan_.tree = std::move(tree);
  }

  uint32_t file_;
  Plan plan_;
  std::map<int, int> node_by_id_;  // IPC id -> tree index
  size_t end_offset_ = 0;
};

}  // namespace

Plan read_ipc_plan(uint32_t file) { return IpcReader(file).read(); }

Plan load_ipc_plan(const std::string& path) {
  return read_ipc_plan(SourceManager::global().load(path));
}

}  // namespace sc::plan
