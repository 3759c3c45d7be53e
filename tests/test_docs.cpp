// The documentation's links: every relative link in every README.md of the source tree names a
// file that exists and, with #anchor, a heading of that file (GitHub's anchors: lowercased,
// punctuation and symbols dropped, spaces turned into hyphens). The top README stays short.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/model/robot_ranges.hpp"
#include "core/model/world.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// GitHub's anchor of a heading's text.
std::string anchor_of(std::string heading) {
  // symbols GitHub drops, as UTF-8
  for (const char* symbol : {"×", "→", "←", "·", "…", "–", "—", "²", "³", "⁻", "¹", "±", "≤", "≥",
                             "√", "∫", "Σ", "≈", "∞"}) {
    for (std::size_t at; (at = heading.find(symbol)) != std::string::npos;) {
      heading.erase(at, std::string(symbol).size());
    }
  }
  std::string out;
  for (const char c : heading) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80 || std::isalnum(u) || c == '-' || c == '_') {
      out += static_cast<char>(u < 0x80 ? std::tolower(u) : u);
    } else if (c == ' ') {
      out += '-';
    }
  }
  return out;
}

std::set<std::string> anchors_in(const fs::path& markdown) {
  std::set<std::string> out;
  std::istringstream lines(text_of(markdown));
  bool fenced = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("```")) fenced = !fenced;
    if (fenced || !line.starts_with("#")) continue;
    const std::size_t text = line.find_first_not_of('#');
    if (text == std::string::npos || line[text] != ' ') continue;
    out.insert(anchor_of(line.substr(text + 1)));
  }
  return out;
}

std::vector<fs::path> readmes() {
  std::vector<fs::path> out;
  const fs::path root = OMNICASTER_SOURCE_DIR;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() &&
        (name.starts_with(".") || name.starts_with("build") || name == "out")) {
      it.disable_recursion_pending();
      continue;
    }
    if (name == "README.md") out.push_back(it->path());
  }
  return out;
}

TEST(Docs, EveryRelativeLinkInEveryReadmeResolves) {
  const std::vector<fs::path> files = readmes();
  ASSERT_GE(files.size(), 8u);  // the top one and the folders'
  const std::regex link(R"(\]\(([^)\s]+)\))");
  int checked = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string text = text_of(file);
    for (auto m = std::sregex_iterator(text.begin(), text.end(), link); m != std::sregex_iterator();
         ++m) {
      const std::string target = (*m)[1].str();
      if (target.starts_with("http://") || target.starts_with("https://")) continue;
      const std::size_t hash = target.find('#');
      const std::string path = target.substr(0, hash);
      const fs::path resolved =
          path.empty() ? file : (file.parent_path() / path).lexically_normal();
      EXPECT_TRUE(fs::exists(resolved)) << target;
      if (hash != std::string::npos && fs::exists(resolved) && resolved.extension() == ".md") {
        EXPECT_TRUE(anchors_in(resolved).contains(target.substr(hash + 1))) << target;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Docs, TheTopReadmeIsShort) {
  std::istringstream lines(text_of(fs::path(OMNICASTER_SOURCE_DIR) / "README.md"));
  int count = 0;
  for (std::string line; std::getline(lines, line);) ++count;
  EXPECT_LE(count, 350);
}

// The command line's reference states every physical range as the code checks it.
TEST(Docs, ThePhysicalRangesAreTheCodes) {
  const std::string text = text_of(fs::path(OMNICASTER_SOURCE_DIR) / "app/cli/README.md");
  for (const auto ranges : {robot_key_ranges(), world_key_ranges()}) {
    for (const KeyRange& r : ranges) {
      const std::string row = "| `" + std::string(r.key) + "` | " + r.range.text() + " |";
      EXPECT_NE(text.find(row), std::string::npos) << "app/cli/README.md lacks the row " << row;
    }
  }
}

}  // namespace
}  // namespace omnicaster
