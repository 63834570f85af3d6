// README.md and every docs/**/*.md page show scene files and an error as they are: every ```toml
// block marked as an excerpt of problems/X.toml is checked line by line against that file, the
// error example is produced by running the CLI on the scene it shows, and every relative link
// and file path the pages name resolves inside the repository.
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

// README.md, then every Markdown page under docs/ (subfolders included), in a fixed order.
std::vector<fs::path> pages() {
  std::vector<fs::path> docs;
  for (const auto& e : fs::recursive_directory_iterator(source / "docs"))
    if (e.is_regular_file() && e.path().extension() == ".md") docs.push_back(e.path());
  std::sort(docs.begin(), docs.end());
  std::vector<fs::path> out{source / "README.md"};
  out.insert(out.end(), docs.begin(), docs.end());
  return out;
}

// A page's path relative to the repository, for messages.
std::string name_of(const fs::path& page) { return page.lexically_relative(source).generic_string(); }

// The text of the first ``` block after position `from` (its fence line excluded); `from` is moved
// past the block. The block must open on the first non-blank line after the line holding `from`
// (a marker names the block right below it, not one further down).
std::string next_block(const std::string& text, std::size_t& from) {
  const auto line_end = text.find('\n', from);
  REQUIRE(line_end != std::string::npos);
  const auto open = text.find("```", line_end);
  REQUIRE(open != std::string::npos);
  CHECK(text.find_first_not_of(" \t\r\n", line_end) == open);  // only blank lines in between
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

TEST_CASE("app: the scene excerpts in README.md and docs/ are lines of the scene files they name, in order and section",
          "[app][readme]") {
  const std::string marker = "<!-- excerpt of ";
  std::vector<std::string> excerpted;  // "page: scene" for every marker
  for (const fs::path& page : pages()) {
    const std::string text = read_file(page);
    for (std::size_t p : markers(text, marker)) {
      const auto name_begin = p + marker.size();
      const std::string name = text.substr(name_begin, text.find(' ', name_begin) - name_begin);
      INFO(name_of(page) << ": excerpt of " << name);
      excerpted.push_back(name_of(page) + ": " + name);
      REQUIRE(fs::exists(source / name));
      std::size_t from = p;
      const auto excerpt = toml_lines(next_block(text, from));
      const auto file = toml_lines(read_file(source / name));
      REQUIRE_FALSE(excerpt.empty());
      std::size_t next = 0;
      for (const auto& line : excerpt) {
        INFO("excerpt line: " << line.code << " (in " << line.section << ")");
        while (next < file.size() && !(file[next].code == line.code && file[next].section == line.section)) ++next;
        CHECK(next < file.size());  // not in the file, or not in this section, or out of order
        if (next == file.size()) break;
        ++next;
      }
    }
  }
  // The README's walk-through and the basin guide's, wherever else excerpts are shown.
  const auto shown = [&](const std::string& entry) {
    return std::find(excerpted.begin(), excerpted.end(), entry) != excerpted.end();
  };
  CHECK(shown("README.md: problems/fig9a_decreasing_map.toml"));
  CHECK(std::any_of(excerpted.begin(), excerpted.end(), [](const std::string& e) {
    return e.ends_with(": problems/basin_friction_bstab.toml");
  }));
  CHECK(excerpted.size() >= 2);
}

TEST_CASE("app: the error example in README.md or docs/ is what quench check prints for the scene it shows",
          "[app][readme][cli]") {
  const std::string marker = "<!-- error example:";
  std::vector<std::pair<fs::path, std::size_t>> found;
  for (const fs::path& page : pages())
    for (std::size_t p : markers(read_file(page), marker)) found.emplace_back(page, p);
  REQUIRE(found.size() == 1);
  INFO(name_of(found[0].first) << ": error example");
  const std::string text = read_file(found[0].first);
  std::size_t from = found[0].second;
  const std::string scene = next_block(text, from);
  // The printed error is the next block, after one line of prose.
  const auto open = text.find("```", from);
  REQUIRE(open != std::string::npos);
  from = text.rfind('\n', open);
  const std::string expected = next_block(text, from);
  TempDir dir;
  fs::create_directories(dir / "problems");
  write_file(dir / "problems" / "bad.toml", scene);
  const auto r = run_quench("check problems/bad.toml", dir.path(), "cd " + shell_quote(dir.path().string()) + " &&");
  CHECK(r.status == 2);
  CHECK(r.output == expected);
  CHECK_FALSE(fs::exists(dir / "results"));
}

namespace {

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

// `p` exists and, with every "..", symlink and "." resolved, lies inside the repository.
bool inside_repository(const fs::path& p) {
  if (!fs::exists(p)) return false;
  const fs::path root = fs::canonical(source), target = fs::canonical(p);
  const auto rel = target.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

TEST_CASE("app: every relative link and every file path in README.md and docs/ resolves inside the repository",
          "[app][readme]") {
  const std::vector<fs::path> all = pages();
  // The guides are pages too: a check that missed them would pass on any link they hold.
  REQUIRE(std::any_of(all.begin(), all.end(), [](const fs::path& p) { return p.parent_path().filename() == "guide"; }));
  // Paths the prose names that are not meant to exist here: the error example's scene (the test
  // above writes it), the friction-law tutorial's new files, a path in another project, the
  // example of a scene in a subfolder.
  const std::vector<std::string> illustrative{"problems/bad.toml", "include/quench/model/pad_law.hpp", "src/model/pad_law.cpp",
                                              "tests/integration/friction", "problems/pads/a.toml"};
  for (const auto& page : all) {
    const std::string text = prose_of(read_file(page));
    REQUIRE_FALSE(text.empty());
    for (const std::string& link : relative_links(text)) {
      INFO(name_of(page) << " links to " << link);
      CHECK(inside_repository(page.parent_path() / link));
    }
    for (const std::string& path : path_spans(text)) {
      if (std::find(illustrative.begin(), illustrative.end(), path) != illustrative.end()) continue;
      INFO(name_of(page) << " names " << path);
      CHECK(inside_repository(source / path));
    }
  }
}
