// README.md shows scene files and an error as they are (issue 10, item 8): every ```toml block
// marked as an excerpt of problems/X.toml is checked line by line against that file, and the
// error example is produced by running the CLI on the scene it shows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "app_test_util.hpp"

using namespace quench::app::test;

namespace fs = std::filesystem;

namespace {
const fs::path source = QUENCH_SOURCE_DIR;

// The text of the first ``` block after position `from` (its fence line excluded); `from` is moved
// past the block.
std::string next_block(const std::string& text, std::size_t& from) {
  const auto open = text.find("```", from);
  REQUIRE(open != std::string::npos);
  const auto body = text.find('\n', open) + 1;
  const auto close = text.find("\n```", body - 1);
  REQUIRE(close != std::string::npos);
  from = close + 4;
  return text.substr(body, close + 1 - body);
}

// A TOML line without its comment and surrounding blanks ('#' inside a string is kept).
std::string code_of(const std::string& line) {
  std::string out;
  bool in_string = false;
  for (char c : line) {
    if (c == '"') in_string = !in_string;
    if (c == '#' && !in_string) break;
    out += c;
  }
  const auto b = out.find_first_not_of(" \t\r");
  const auto e = out.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : out.substr(b, e - b + 1);
}

struct TomlLine {
  std::string section;  ///< the table header it sits under ("" before the first)
  std::string code;
};
std::vector<TomlLine> toml_lines(const std::string& text) {
  std::vector<TomlLine> out;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    const std::string code = code_of(line);
    if (code.empty()) continue;
    if (code.front() == '[') section = code;
    out.push_back({section, code});
  }
  return out;
}

std::vector<std::size_t> markers(const std::string& text, const std::string& marker) {
  std::vector<std::size_t> at;
  for (auto p = text.find(marker); p != std::string::npos; p = text.find(marker, p + 1)) at.push_back(p);
  return at;
}
}  // namespace

TEST_CASE("app: README's scene excerpts are lines of the scene files they name, in order and section", "[app][readme]") {
  const std::string readme = read_file(source / "README.md");
  const std::string marker = "<!-- excerpt of ";
  const auto at = markers(readme, marker);
  REQUIRE(at.size() >= 2);  // the fig9a and basin walk-throughs
  for (std::size_t p : at) {
    const auto name_begin = p + marker.size();
    const std::string name = readme.substr(name_begin, readme.find(' ', name_begin) - name_begin);
    INFO("README excerpt of " << name);
    REQUIRE(fs::exists(source / name));
    std::size_t from = p;
    const auto excerpt = toml_lines(next_block(readme, from));
    const auto file = toml_lines(read_file(source / name));
    REQUIRE_FALSE(excerpt.empty());
    std::size_t next = 0;
    for (const auto& line : excerpt) {
      INFO("README line: " << line.code << " (in " << line.section << ")");
      while (next < file.size() && !(file[next].code == line.code && file[next].section == line.section)) ++next;
      CHECK(next < file.size());  // not in the file, or not in this section, or out of order
      if (next == file.size()) break;
      ++next;
    }
  }
}

TEST_CASE("app: README's error example is what quench check prints for the scene it shows", "[app][readme][cli]") {
  const std::string readme = read_file(source / "README.md");
  const auto at = markers(readme, "<!-- error example:");
  REQUIRE(at.size() == 1);
  std::size_t from = at[0];
  const std::string scene = next_block(readme, from);
  const std::string expected = next_block(readme, from);
  TempDir dir;
  fs::create_directories(dir / "problems");
  write_file(dir / "problems" / "bad.toml", scene);
  const auto r = run_quench("check problems/bad.toml", dir.path(), "cd " + shell_quote(dir.path().string()) + " &&");
  CHECK(r.status == 2);
  CHECK(r.output == expected);
  CHECK_FALSE(fs::exists(dir / "results"));
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` without its fenced ``` blocks (code, where "](" and backticks mean something else).
std::string prose_of(const std::string& text) {
  std::string out;
  std::size_t at = 0;
  for (auto open = text.find("```"); open != std::string::npos; open = text.find("```", at)) {
    out += text.substr(at, open - at);
    const auto close = text.find("```", open + 3);
    if (close == std::string::npos) return out;
    at = close + 3;
  }
  return out + text.substr(at);
}

// Every relative Markdown link or image target `](target)` of `text` (anchors and URLs skipped;
// a "#fragment" is cut off).
std::vector<std::string> relative_links(const std::string& text) {
  std::vector<std::string> out;
  for (auto p = text.find("]("); p != std::string::npos; p = text.find("](", p + 2)) {
    const auto end = text.find(')', p + 2);
    if (end == std::string::npos) break;
    std::string target = text.substr(p + 2, end - p - 2);
    if (target.empty() || target[0] == '#' || target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0)
      continue;
    if (const auto hash = target.find('#'); hash != std::string::npos) target.erase(hash);
    out.push_back(target);
  }
  return out;
}

// Every `code span` that names a repository path (starts with a top-level folder of the project
// and has no placeholder such as <scene> or X): the files the prose points the reader at.
std::vector<std::string> path_spans(const std::string& text) {
  static const std::vector<std::string> roots{"include/", "src/", "tests/", "bench/", "problems/", "docs/", "scripts/", ".ci/", "examples/", "cmake/"};
  std::vector<std::string> out;
  for (auto p = text.find('`'); p != std::string::npos;) {
    const auto end = text.find('`', p + 1);
    if (end == std::string::npos) break;
    const std::string span = text.substr(p + 1, end - p - 1);
    p = text.find('`', end + 1);
    if (span.find_first_of(" <>*…{}$X") != std::string::npos) continue;
    if (std::any_of(roots.begin(), roots.end(), [&](const std::string& r) { return span.rfind(r, 0) == 0; }))
      out.push_back(span);
  }
  return out;
}

}  // namespace

TEST_CASE("app: every relative link and every file path in README.md and docs/ resolves inside the repository",
          "[app][readme]") {
  std::vector<fs::path> pages{source / "README.md"};
  for (const auto& e : fs::directory_iterator(source / "docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path());
  // Paths the prose names that are not meant to exist here: the error example's scene (the test
  // above writes it), the friction-law tutorial's new files, a path in another project, the
  // example of a scene in a subfolder.
  const std::vector<std::string> illustrative{"problems/bad.toml", "include/quench/pad_law.hpp", "src/pad_law.cpp",
                                              "tests/integration/friction", "problems/pads/a.toml"};
  for (const auto& page : pages) {
    const std::string text = prose_of(read_text(page));
    REQUIRE_FALSE(text.empty());
    for (const std::string& link : relative_links(text)) {
      INFO(page.filename().string() << " links to " << link);
      CHECK(fs::exists(page.parent_path() / link));
    }
    for (const std::string& path : path_spans(text)) {
      if (std::find(illustrative.begin(), illustrative.end(), path) != illustrative.end()) continue;
      INFO(page.filename().string() << " names " << path);
      CHECK(fs::exists(source / path));
    }
  }
}
