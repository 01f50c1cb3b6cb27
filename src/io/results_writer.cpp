#include "fracopt/io/results_writer.hpp"

#include <array>
#include <cerrno>
#include <fcntl.h>
#include <stdexcept>
#include <sys/file.h>
#include <system_error>
#include <unistd.h>

#include <H5Cpp.h>

#include "fracopt/io/atomic_file.hpp"
#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/xdmf.hpp"

namespace fracopt::io {
namespace {

struct SeriesColumn {
  const char* name;
  const char* units;
  bool integer;
};
constexpr std::array<SeriesColumn, 6> kSeries = {{{"time_s", "s", false},
                                                  {"injected", "1", true},
                                                  {"settled", "1", true},
                                                  {"exited", "1", true},
                                                  {"bank_height_m", "m", false},
                                                  {"pore_volume_ratio", "1", false}}};

H5::DataSet create_appendable(H5::Group& group, const SeriesColumn& c) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 256;
  H5::DataSpace space(1, &zero, &unlimited);
  H5::DSetCreatPropList props;
  props.setChunk(1, &chunk);
  H5::DataSet ds = group.createDataSet(
      c.name, c.integer ? H5::PredType::STD_U64LE : H5::PredType::IEEE_F64LE, space, props);
  h5::write_string_attribute(ds, "units", c.units);
  return ds;
}

template <class T>
void append(H5::DataSet& ds, hsize_t row, const T& value, const H5::PredType& mem_type) {
  const hsize_t size = row + 1, one = 1;
  ds.extend(&size);
  H5::DataSpace file_space = ds.getSpace();
  file_space.selectHyperslab(H5S_SELECT_SET, &one, &row);
  const H5::DataSpace mem_space(1, &one);
  ds.write(&value, mem_type, mem_space, file_space);
}

// HDF5 opens a file it creates with O_TRUNC and only then takes its lock, so a second run with
// the same --out would empty the first one's file before failing. Test the lock first, on a
// descriptor that truncates nothing; the window between this and HDF5's own lock is a run
// starting within microseconds of another.
void refuse_if_file_locked(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return;  // HDF5 will say why it cannot create it
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  if (!held) ::flock(fd, LOCK_UN);
  ::close(fd);
  if (held) {
    throw std::runtime_error(file.string() +
                             ": another process is writing it (it holds the file's lock); "
                             "give this run another --out");
  }
}

void check_length(std::size_t got, std::size_t want, const char* what) {
  if (got != want)
    throw std::invalid_argument(std::string("ResultsWriter::write_snapshot: ") + what + " has " +
                                std::to_string(got) + " entries, expected " + std::to_string(want));
}

}  // namespace

std::filesystem::path xdmf_path_for(const std::filesystem::path& results_path) {
  std::filesystem::path p = results_path;
  p.replace_extension(".xmf");
  return p;
}

struct ResultsWriter::State {
  H5::H5File file;
  H5::Group series;
  std::array<H5::DataSet, 6> columns;
  hsize_t rows = 0;
  double last_time_s = 0.0;
  H5::Group snapshots;
  std::vector<XdmfSnapshot> written;
  GridInfo grid;
  bool has_summary = false;
};

ResultsWriter::ResultsWriter(std::filesystem::path path, const std::string& design_json,
                             const std::string& design_schema, const GridInfo& grid)
    : path_(std::move(path)), state_(std::make_unique<State>()) {
  H5::Exception::dontPrint();  // errors travel as exceptions, never to the terminal
  const auto tmp = partial_path(path_);
  refuse_if_file_locked(tmp);
  try {
    State& s = *state_;
    s.grid = grid;
    s.file = create_hdf5_file(tmp.string());
    h5::write_string_attribute(s.file, "schema", std::string(kResultsSchema));
    H5::Group design = s.file.createGroup("/design");
    h5::write_string_attribute(design, "json", design_json);
    h5::write_string_attribute(design, "schema", design_schema);
    H5::Group g = s.file.createGroup("/grid");
    h5::write_uint64_attribute(g, "shape", grid.shape);
    h5::write_double_attribute(g, "origin_m", grid.origin_m);
    h5::write_double_attribute(g, "spacing_m", grid.spacing_m);
    s.series = s.file.createGroup("/series");
    for (std::size_t c = 0; c < kSeries.size(); ++c)
      s.columns[c] = create_appendable(s.series, kSeries[c]);
    s.snapshots = s.file.createGroup("/snapshots");
  } catch (const H5::Exception& e) {
    throw std::runtime_error(tmp.string() +
                             ": cannot create the results file: " + e.getDetailMsg());
  }
}

ResultsWriter::ResultsWriter(std::filesystem::path path, const ResultsWriterState& st)
    : path_(std::move(path)), state_(std::make_unique<State>()) {
  H5::Exception::dontPrint();
  const auto tmp = partial_path(path_);
  try {
    State& s = *state_;
    s.file = open_hdf5_file_for_append(tmp.string());
    s.series = s.file.openGroup("/series");
    for (std::size_t c = 0; c < kSeries.size(); ++c) {
      s.columns[c] = s.series.openDataSet(kSeries[c].name);
      hsize_t rows = 0;
      s.columns[c].getSpace().getSimpleExtentDims(&rows);
      if (rows != st.rows)
        throw std::runtime_error(tmp.string() + ": /series/" + kSeries[c].name + " has " +
                                 std::to_string(rows) + " rows, the checkpoint says " +
                                 std::to_string(st.rows));
    }
    s.snapshots = s.file.openGroup("/snapshots");
    if (s.snapshots.getNumObjs() != st.written.size())
      throw std::runtime_error(
          tmp.string() + ": /snapshots has " + std::to_string(s.snapshots.getNumObjs()) +
          " snapshots, the checkpoint says " + std::to_string(st.written.size()));
    s.rows = st.rows;
    s.last_time_s = st.last_time_s;
    s.written = st.written;
    s.grid = st.grid;
    s.has_summary = st.has_summary;
  } catch (const H5::Exception& e) {
    throw std::runtime_error(tmp.string() +
                             ": cannot continue the results file: " + e.getDetailMsg());
  }
}

void ResultsWriter::refuse_if_locked(const std::filesystem::path& path) {
  refuse_if_file_locked(partial_path(path));
}

void ResultsWriter::flush() {
  if (!state_) throw std::logic_error("ResultsWriter: already closed");
  try {
    state_->file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(partial_path(path_).string() +
                             ": cannot write the results file: " + e.getDetailMsg());
  }
}

ResultsWriterState ResultsWriter::state() const {
  if (!state_) throw std::logic_error("ResultsWriter: already closed");
  const State& s = *state_;
  return {s.rows, s.last_time_s, s.written, s.grid, s.has_summary};
}

ResultsWriter::~ResultsWriter() {
  if (!state_) return;
  try {
    state_->file.close();  // stays as <path>.partial
  } catch (...) {
  }
}

void ResultsWriter::append_series(const SeriesRow& r) {
  if (!state_) throw std::logic_error("ResultsWriter: already closed");
  State& s = *state_;
  if (s.rows > 0 && !(r.time_s > s.last_time_s))
    throw std::invalid_argument("ResultsWriter::append_series: times must increase");
  const auto d = H5::PredType::NATIVE_DOUBLE;
  const auto u = H5::PredType::NATIVE_UINT64;
  append(s.columns[0], s.rows, r.time_s, d);
  append(s.columns[1], s.rows, r.injected, u);
  append(s.columns[2], s.rows, r.settled, u);
  append(s.columns[3], s.rows, r.exited, u);
  append(s.columns[4], s.rows, r.bank_height_m, d);
  append(s.columns[5], s.rows, r.pore_volume_ratio, d);
  ++s.rows;
  s.last_time_s = r.time_s;
}

void ResultsWriter::write_snapshot(double time_s, const ParticleSnapshotView& p,
                                   const FluidSnapshotView* fluid) {
  if (!state_) throw std::logic_error("ResultsWriter: already closed");
  State& s = *state_;
  const std::size_t n = p.x.size();
  check_length(p.y.size(), n, "y");
  check_length(p.z.size(), n, "z");
  check_length(p.vx.size(), n, "vx");
  check_length(p.vy.size(), n, "vy");
  check_length(p.vz.size(), n, "vz");
  check_length(p.radius.size(), n, "radius");
  check_length(p.age_s.size(), n, "age_s");
  check_length(p.cluster.size(), n, "cluster");
  const std::size_t cells = s.grid.cells();
  if (fluid) {
    check_length(fluid->ux.size(), cells, "fluid ux");
    check_length(fluid->uy.size(), cells, "fluid uy");
    check_length(fluid->uz.size(), cells, "fluid uz");
    check_length(fluid->pressure.size(), cells, "fluid pressure");
    check_length(fluid->void_fraction.size(), cells, "fluid void_fraction");
  }
  if (!s.written.empty() && !(time_s > s.written.back().time_s))
    throw std::invalid_argument("ResultsWriter::write_snapshot: times must increase");

  const std::size_t k = s.written.size();
  H5::Group snap = s.snapshots.createGroup(std::to_string(k));
  const double t[1] = {time_s};
  h5::write_double_attribute(snap, "time_s", t);
  // The attribute is an array of one; readers and ParaView take element 0.

  std::vector<double> xyz(3 * n);
  auto interleave = [&](std::span<const double> a, std::span<const double> b,
                        std::span<const double> c) {
    for (std::size_t i = 0; i < n; ++i) {
      xyz[3 * i] = a[i];
      xyz[3 * i + 1] = b[i];
      xyz[3 * i + 2] = c[i];
    }
    return std::span<const double>(xyz);
  };
  const std::array<hsize_t, 2> n3{n, 3};
  const std::array<hsize_t, 1> n1{n};
  H5::Group pg = snap.createGroup("particles");
  h5::write_dataset(pg, "position", n3, interleave(p.x, p.y, p.z), "m");
  h5::write_dataset(pg, "velocity", n3, interleave(p.vx, p.vy, p.vz), "m/s");
  h5::write_dataset(pg, "radius", n1, p.radius, "m");
  h5::write_dataset(pg, "age_s", n1, p.age_s, "s");
  h5::write_dataset(pg, "cluster", n1, p.cluster, "1");
  std::vector<std::int32_t> connectivity(n);
  for (std::size_t i = 0; i < n; ++i) connectivity[i] = static_cast<std::int32_t>(i);
  h5::write_dataset(pg, "connectivity", n1, std::span<const std::int32_t>(connectivity), "1");

  if (fluid) {
    const std::array<hsize_t, 2> c3{cells, 3};
    const std::array<hsize_t, 1> c1{cells};
    H5::Group fg = snap.createGroup("fluid");
    std::vector<double> uvw(3 * cells);
    for (std::size_t i = 0; i < cells; ++i) {
      uvw[3 * i] = fluid->ux[i];
      uvw[3 * i + 1] = fluid->uy[i];
      uvw[3 * i + 2] = fluid->uz[i];
    }
    h5::write_dataset(fg, "velocity", c3, std::span<const double>(uvw), "m/s");
    h5::write_dataset(fg, "pressure", c1, fluid->pressure, "Pa");
    h5::write_dataset(fg, "void_fraction", c1, fluid->void_fraction, "1");
  }
  s.written.push_back({k, time_s, n, fluid != nullptr});
}

void ResultsWriter::write_summary(const Summary& summary) {
  if (!state_) throw std::logic_error("ResultsWriter: already closed");
  State& s = *state_;
  const std::string text = to_json(summary).dump();
  H5::Group g =
      s.file.nameExists("/summary") ? s.file.openGroup("/summary") : s.file.createGroup("/summary");
  h5::write_string_attribute(g, "json", text);
  s.has_summary = true;
}

void ResultsWriter::close() {
  if (!state_) throw std::logic_error("ResultsWriter: already closed");
  if (!state_->has_summary)
    throw std::logic_error(
        "ResultsWriter::close: write_summary first (a results file always has one)");
  const auto xmf = xdmf_path_for(path_);
  const std::string doc = xdmf_document(path_.filename().string(), state_->grid, state_->written);
  // Every object is closed before the file, and the file flushed: H5File::close() with objects
  // still open only defers the real close to the last one, whose destructor swallows a failed
  // write (a full disk), and the truncated file would be renamed into place as finished.
  try {
    State& s = *state_;
    for (auto& c : s.columns) c.close();
    s.series.close();
    s.snapshots.close();
    s.file.flush(H5F_SCOPE_GLOBAL);
    s.file.close();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(partial_path(path_).string() +
                             ": cannot write the results file: " + e.getDetailMsg());
  }
  state_.reset();
  std::error_code ec;
  std::filesystem::rename(partial_path(path_), path_, ec);
  if (ec) throw std::runtime_error(path_.string() + ": cannot rename the finished file into place");
  write_text_atomically(xmf, doc);
}

std::size_t ResultsWriter::snapshot_count() const {
  return state_ ? state_->written.size() : 0;
}

}  // namespace fracopt::io
