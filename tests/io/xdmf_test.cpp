#include "fracopt/io/xdmf.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unistd.h>
#include <vector>

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/results_writer.hpp"

namespace fracopt::io {
namespace {

namespace fs = std::filesystem;

// Just enough XML to check the sidecar: elements, attributes, text, the five entities. Throws
// on anything malformed (unclosed or mismatched tags, bad attributes, trailing content).
struct Node {
  std::string name;
  std::map<std::string, std::string> attr;
  std::string text;
  std::vector<Node> children;
  std::vector<const Node*> all(const std::string& n) const {
    std::vector<const Node*> out;
    if (name == n) out.push_back(this);
    for (const auto& c : children)
      for (const Node* m : c.all(n)) out.push_back(m);
    return out;
  }
  const Node& child(const std::string& n) const {
    for (const auto& c : children)
      if (c.name == n) return c;
    throw std::runtime_error("no child " + n + " in " + name);
  }
};

class Xml {
 public:
  explicit Xml(std::string s) : s_(std::move(s)) {}
  Node document() {
    skip_space();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      i_ = s_.find("?>", i_);
      if (i_ == std::string::npos) fail("unterminated declaration");
      i_ += 2;
    }
    skip_space();
    Node root = element();
    skip_space();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error("xml at " + std::to_string(i_) + ": " + why);
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string name() {
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                              s_[i_] == ':' || s_[i_] == '-' || s_[i_] == '.'))
      ++i_;
    if (b == i_) fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string unescape(const std::string& t) {
    std::string out;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] != '&') {
        out += t[k];
        continue;
      }
      const auto e = t.find(';', k);
      if (e == std::string::npos) fail("bad entity");
      const auto ent = t.substr(k + 1, e - k - 1);
      const std::map<std::string, char> known = {
          {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
      if (!known.count(ent)) fail("unknown entity " + ent);
      out += known.at(ent);
      k = e;
    }
    return out;
  }
  Node element() {
    if (s_[i_] != '<') fail("expected <");
    ++i_;
    Node n;
    n.name = name();
    for (;;) {
      skip_space();
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return n;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = name();
      skip_space();
      if (s_[i_] != '=') fail("expected =");
      ++i_;
      skip_space();
      const char q = s_[i_];
      if (q != '"' && q != '\'') fail("expected a quoted value");
      const auto e = s_.find(q, i_ + 1);
      if (e == std::string::npos) fail("unterminated value");
      if (!n.attr.emplace(key, unescape(s_.substr(i_ + 1, e - i_ - 1))).second)
        fail("duplicate attribute " + key);
      i_ = e + 1;
    }
    for (;;) {
      if (i_ >= s_.size()) fail("unclosed <" + n.name + ">");
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (name() != n.name) fail("mismatched </...> for <" + n.name + ">");
        skip_space();
        if (s_[i_] != '>') fail("expected >");
        ++i_;
        return n;
      }
      if (s_[i_] == '<') {
        n.children.push_back(element());
      } else {
        const auto e = s_.find('<', i_);
        n.text += unescape(s_.substr(i_, e - i_));
        i_ = e;
      }
    }
  }
  std::string s_;
  std::size_t i_ = 0;
};

std::string trim(const std::string& t) {
  const auto b = t.find_first_not_of(" \n\t");
  const auto e = t.find_last_not_of(" \n\t");
  return b == std::string::npos ? "" : t.substr(b, e - b + 1);
}

std::vector<hsize_t> dims_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<hsize_t> d;
  for (hsize_t v; in >> v;) d.push_back(v);
  return d;
}

TEST(Xdmf, MinimalParserRejectsBrokenXml) {
  EXPECT_THROW(Xml("<a><b></a>").document(), std::runtime_error);
  EXPECT_THROW(Xml("<a x=1/>").document(), std::runtime_error);
  EXPECT_THROW(Xml("<a>").document(), std::runtime_error);
  EXPECT_EQ(Xml("<a k=\"&lt;\"><b/>t</a>").document().attr.at("k"), "<");
}

TEST(Xdmf, SidecarReferencesDatasetsThatExistWithTheirDimensions) {
  const auto dir = fs::temp_directory_path() / ("fracopt_xdmf_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto out = dir / "run.h5";
  const GridInfo grid{{5, 4, 1}, {0, 0, -1e-3}, {3e-3, 2e-3, 2e-3}};
  {
    ResultsWriter w(out, "{}", "fracopt.design/1", grid);
    const std::size_t counts[3] = {7, 0, 3};
    std::vector<double> f(grid.cells(), 1.0);
    const FluidSnapshotView fluid{f, f, f, f, f};
    for (int k = 0; k < 3; ++k) {
      const std::size_t n = counts[k];
      std::vector<double> v(n, 0.5);
      std::vector<std::int32_t> c(n, 0);
      w.write_snapshot(0.5 * (k + 1), {v, v, v, v, v, v, v, v, c}, k == 2 ? nullptr : &fluid);
    }
    Summary s;
    s.fidelity = {{"preset", "screening"}};
    w.write_summary(s);
    w.close();
  }
  std::ifstream in(dir / "run.xmf");
  std::stringstream text;
  text << in.rdbuf();
  const Node root = Xml(text.str()).document();
  ASSERT_EQ(root.name, "Xdmf");
  EXPECT_EQ(root.attr.at("Version"), "3.0");
  const Node& domain = root.child("Domain");
  ASSERT_EQ(domain.children.size(), 2u);

  H5::H5File file(out.string(), H5F_ACC_RDONLY);
  std::size_t checked = 0;
  for (const Node* item : root.all("DataItem")) {
    if (item->attr.at("Format") != "HDF") continue;
    const std::string ref = trim(item->text);
    const auto colon = ref.find(':');
    ASSERT_NE(colon, std::string::npos) << ref;
    EXPECT_EQ(ref.substr(0, colon), "run.h5");  // relative to the sidecar, the final name
    const std::string path = ref.substr(colon + 1);
    ASSERT_TRUE(file.nameExists(path)) << path;
    const H5::DataSpace space = file.openDataSet(path).getSpace();
    std::vector<hsize_t> d(static_cast<std::size_t>(space.getSimpleExtentNdims()));
    space.getSimpleExtentDims(d.data());
    EXPECT_EQ(d, dims_of(item->attr.at("Dimensions"))) << path;
    ++checked;
  }
  EXPECT_EQ(checked, 2 * 6 + 2 * 3u);  // two particle snapshots (0 and 2), two fluid ones

  for (const Node& series : domain.children) {
    EXPECT_EQ(series.attr.at("GridType"), "Collection");
    EXPECT_EQ(series.attr.at("CollectionType"), "Temporal");
    for (const Node& g : series.children) {
      const Node& topo = g.child("Topology");
      const double t = std::stod(g.child("Time").attr.at("Value"));
      if (series.attr.at("Name") == "particles") {
        EXPECT_EQ(topo.attr.at("TopologyType"), "Polyvertex");
        const std::string ref = trim(topo.child("DataItem").text);
        const auto conn = h5::read_int32s(file.openGroup("/"), ref.substr(ref.find(':') + 1));
        ASSERT_EQ(std::to_string(conn.size()), topo.attr.at("NumberOfElements"));
        for (std::size_t i = 0; i < conn.size(); ++i) EXPECT_EQ(conn[i], static_cast<int>(i));
        EXPECT_TRUE(t == 0.5 || t == 1.5) << t;  // the empty snapshot at 1.0 s is left out
      } else {
        EXPECT_EQ(topo.attr.at("TopologyType"), "3DCoRectMesh");
        EXPECT_EQ(topo.attr.at("Dimensions"), "2 5 6");  // points, z y x
        for (const Node& a : g.children)
          if (a.name == "Attribute") {
            EXPECT_EQ(a.attr.at("Center"), "Cell");
          }
        EXPECT_TRUE(t == 0.5 || t == 1.0) << t;
      }
    }
  }
  fs::remove_all(dir);
}

TEST(Xdmf, EscapesTheFileNameAndOmitsEmptySeries) {
  const std::string doc =
      xdmf_document("a&b.h5", {{1, 1, 1}, {0, 0, 0}, {1, 1, 1}}, {{0, 0.1, 2, false}});
  const Node root = Xml(doc).document();
  ASSERT_EQ(root.child("Domain").children.size(), 1u);  // particles only, no fluid series
  EXPECT_EQ(trim(root.all("DataItem").front()->text).rfind("a&b.h5:", 0), 0u);
  EXPECT_EQ(Xml(xdmf_document("r.h5", {}, {})).document().child("Domain").children.size(), 0u);
}

}  // namespace
}  // namespace fracopt::io
