// Every file in tests/design/bad/ is one real defect: it must give exactly one message, at the
// pointer (or line:column) listed in bad/expected.tsv, containing the listed fragment.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kBad = fs::path(FRACOPT_SOURCE_DIR) / "tests/design/bad";

struct Case {
  std::string file, where, fragment;
};

std::vector<Case> read_manifest() {
  std::ifstream in(kBad / "expected.tsv");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    Case c;
    std::getline(row, c.file, '\t');
    std::getline(row, c.where, '\t');
    std::getline(row, c.fragment);
    cases.push_back(c);
  }
  return cases;
}

TEST(BadDesigns, ManifestListsEveryFileAndAtLeast25) {
  std::set<std::string> on_disk, listed;
  for (const auto& e : fs::directory_iterator(kBad)) {
    if (e.path().extension() == ".json") on_disk.insert(e.path().filename().string());
  }
  for (const auto& c : read_manifest()) listed.insert(c.file);
  EXPECT_EQ(on_disk, listed);
  EXPECT_GE(listed.size(), 25u);
}

TEST(BadDesigns, EachGivesOneMessageAtItsPointer) {
  const auto cases = read_manifest();
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const fs::path path = kBad / c.file;
    try {
      fracopt::design::load_design_file(path);
      ADD_FAILURE() << "accepted a bad design";
    } catch (const fracopt::InputError& e) {
      ASSERT_EQ(e.messages().size(), 1u) << e.what();
      const std::string& m = e.messages()[0];
      // A pointer follows "file: "; a line:column follows "file:"; nothing: the file alone.
      std::string prefix = path.string();
      if (c.where.empty()) {
        prefix += ": ";
      } else if (c.where[0] == '/') {
        prefix += ": " + c.where + ": ";
      } else {
        prefix += ":" + c.where + ": ";
      }
      EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
      EXPECT_NE(m.find(c.fragment), std::string::npos) << m;
    }
  }
}

TEST(BadDesigns, MissingFileAndDirectoryAreClearErrors) {
  try {
    fracopt::design::load_design_file(kBad / "no-such-design.json");
    ADD_FAILURE();
  } catch (const fracopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-design.json: cannot read: no such file"),
              std::string::npos);
  }
  try {
    fracopt::design::load_design_file(kBad);
    ADD_FAILURE();
  } catch (const fracopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
}

}  // namespace
