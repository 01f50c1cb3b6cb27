#include "fracopt/io/xdmf.hpp"

#include <cstdio>
#include <sstream>

#include "fracopt/io/xml_escape.hpp"

namespace fracopt::io {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Results paths come from the user; the five XML specials must not break the document.
std::string escape(const std::string& s) {
  return xml_escape(s);
}

void data_item(std::ostringstream& x, const std::string& indent, const std::string& dims,
               bool integer, const std::string& h5, const std::string& dataset) {
  x << indent << "<DataItem Dimensions=\"" << dims << "\" NumberType=\""
    << (integer ? "Int" : "Float") << "\" Precision=\"" << (integer ? 4 : 8) << "\" Format=\"HDF\">"
    << h5 << ":" << dataset << "</DataItem>\n";
}

void attribute(std::ostringstream& x, const std::string& name, bool vector, const char* center,
               const std::string& dims, bool integer, const std::string& h5,
               const std::string& dataset) {
  x << "        <Attribute Name=\"" << name << "\" AttributeType=\""
    << (vector ? "Vector" : "Scalar") << "\" Center=\"" << center << "\">\n";
  data_item(x, "          ", dims, integer, h5, dataset);
  x << "        </Attribute>\n";
}

}  // namespace

std::string xdmf_document(const std::string& h5_name, const GridInfo& grid,
                          const std::vector<XdmfSnapshot>& snapshots) {
  const std::string h5 = escape(h5_name);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<Xdmf Version=\"3.0\">\n  <Domain>\n";

  bool any_particles = false, any_fluid = false;
  for (const auto& s : snapshots) {
    any_particles = any_particles || s.particles > 0;
    any_fluid = any_fluid || s.has_fluid;
  }
  // An empty collection would show as an empty block; a series with nothing in it is left out.
  if (any_particles)
    x << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots) {
    if (s.particles == 0) continue;
    const std::string base = "/snapshots/" + std::to_string(s.index) + "/particles/";
    const std::string n = std::to_string(s.particles);
    x << "      <Grid Name=\"particles_" << s.index << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << number(s.time_s) << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
      << "\" NodesPerElement=\"1\">\n";
    data_item(x, "          ", n, true, h5, base + "connectivity");
    x << "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n";
    data_item(x, "          ", n + " 3", false, h5, base + "position");
    x << "        </Geometry>\n";
    attribute(x, "velocity", true, "Node", n + " 3", false, h5, base + "velocity");
    attribute(x, "radius", false, "Node", n, false, h5, base + "radius");
    attribute(x, "age_s", false, "Node", n, false, h5, base + "age_s");
    attribute(x, "cluster", false, "Node", n, true, h5, base + "cluster");
    x << "      </Grid>\n";
  }
  if (any_particles) x << "    </Grid>\n";

  // CoRectMesh sizes, origin and spacing are written slowest axis first: z y x. The topology
  // counts points, one more than cells along each axis.
  const auto& g = grid;
  const std::string cells = std::to_string(g.cells());
  if (any_fluid)
    x << "    <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots) {
    if (!s.has_fluid) continue;
    const std::string base = "/snapshots/" + std::to_string(s.index) + "/fluid/";
    x << "      <Grid Name=\"fluid_" << s.index << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << number(s.time_s) << "\"/>\n"
      << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << g.shape[2] + 1 << " "
      << g.shape[1] + 1 << " " << g.shape[0] + 1 << "\"/>\n"
      << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << "          <DataItem Name=\"Origin\" Dimensions=\"3\" NumberType=\"Float\" "
         "Precision=\"8\" Format=\"XML\">"
      << number(g.origin_m[2]) << " " << number(g.origin_m[1]) << " " << number(g.origin_m[0])
      << "</DataItem>\n"
      << "          <DataItem Name=\"Spacing\" Dimensions=\"3\" NumberType=\"Float\" "
         "Precision=\"8\" Format=\"XML\">"
      << number(g.spacing_m[2]) << " " << number(g.spacing_m[1]) << " " << number(g.spacing_m[0])
      << "</DataItem>\n"
      << "        </Geometry>\n";
    attribute(x, "velocity", true, "Cell", cells + " 3", false, h5, base + "velocity");
    attribute(x, "pressure", false, "Cell", cells, false, h5, base + "pressure");
    attribute(x, "void_fraction", false, "Cell", cells, false, h5, base + "void_fraction");
    x << "      </Grid>\n";
  }
  if (any_fluid) x << "    </Grid>\n";
  x << "  </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace fracopt::io
