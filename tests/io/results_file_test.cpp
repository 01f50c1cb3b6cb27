#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>
#include <vector>

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/atomic_file.hpp"
#include "fracopt/io/global_heap_check.hpp"
#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/optimize_results_reader.hpp"
#include "fracopt/io/results_reader.hpp"
#include "fracopt/io/results_writer.hpp"

namespace fracopt::io {
namespace {

namespace fs = std::filesystem;

class ResultsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fracopt_results_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const GridInfo kGrid{{4, 3, 1}, {0.0, 0.0, -1e-3}, {3e-3, 2e-3, 2e-3}};
const std::string kDesign = R"({"schema": "fracopt.design/1", "name": "tiny"})";

Summary summary() {
  Summary s;
  s.design = "tiny";
  s.pore_volume_ratio = 0.25;
  s.fidelity = {{"preset", "screening"}};
  return s;
}

struct Particles {
  std::vector<double> x, y, z, vx, vy, vz, r, age;
  std::vector<std::int32_t> cluster;
  explicit Particles(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      x.push_back(1e-3 * i);
      y.push_back(2e-3 * i);
      z.push_back(-0.5e-3);
      vx.push_back(0.1 * i);
      vy.push_back(-0.2);
      vz.push_back(0.0);
      r.push_back(0.2e-3);
      age.push_back(0.01 * i);
      cluster.push_back(i % 2 ? -1 : static_cast<std::int32_t>(i / 2));
    }
  }
  ParticleSnapshotView view() const { return {x, y, z, vx, vy, vz, r, age, cluster}; }
};

struct Fluid {
  std::vector<double> ux, uy, uz, p, eps;
  Fluid() {
    for (std::size_t c = 0; c < kGrid.cells(); ++c) {
      ux.push_back(0.27 + c);
      uy.push_back(0.01);
      uz.push_back(0.0);
      p.push_back(100.0 - c);
      eps.push_back(0.9);
    }
  }
  FluidSnapshotView view() const { return {ux, uy, uz, p, eps}; }
};

void write_sample(const fs::path& out) {
  ResultsWriter w(out, kDesign, "fracopt.design/1", kGrid);
  for (int k = 0; k < 3; ++k)
    w.append_series({0.05 * (k + 1), 100u * (k + 1), 10u * k, 1u * k, 1e-3 * k, 0.1 * k});
  const Particles p5(5), p0(0);
  const Fluid f;
  const FluidSnapshotView fv = f.view();
  w.write_snapshot(0.5, p5.view(), &fv);
  w.write_snapshot(1.0, p0.view());
  w.write_summary(summary());
  w.close();
}

TEST_F(ResultsFile, RoundTrip) {
  const auto out = dir_ / "run.h5";
  write_sample(out);
  ResultsReader r(out);
  EXPECT_EQ(r.read_design_json(), kDesign);
  EXPECT_EQ(r.read_design_schema(), "fracopt.design/1");
  EXPECT_EQ(r.read_grid(), kGrid);
  const Series s = r.read_series();
  EXPECT_EQ(s.time_s, (std::vector<double>{0.05, 0.1, 0.05 * 3}));
  EXPECT_EQ(s.injected, (std::vector<std::uint64_t>{100, 200, 300}));
  EXPECT_EQ(s.settled, (std::vector<std::uint64_t>{0, 10, 20}));
  EXPECT_EQ(s.exited, (std::vector<std::uint64_t>{0, 1, 2}));
  EXPECT_EQ(s.bank_height_m[2], 2e-3);
  EXPECT_EQ(s.pore_volume_ratio[1], 0.1);
  ASSERT_EQ(r.snapshot_count(), 2u);
  const Snapshot a = r.read_snapshot(0);
  const Particles p5(5);
  EXPECT_EQ(a.time_s, 0.5);
  ASSERT_EQ(a.particle_count(), 5u);
  EXPECT_EQ(a.position[3 * 4 + 0], p5.x[4]);
  EXPECT_EQ(a.position[3 * 4 + 1], p5.y[4]);
  EXPECT_EQ(a.position[3 * 4 + 2], p5.z[4]);
  EXPECT_EQ(a.velocity[3 * 3], p5.vx[3]);
  EXPECT_EQ(a.radius, p5.r);
  EXPECT_EQ(a.age_s, p5.age);
  EXPECT_EQ(a.cluster, p5.cluster);
  ASSERT_TRUE(a.has_fluid);
  const Fluid f;
  EXPECT_EQ(a.fluid_velocity[3 * 7], f.ux[7]);
  EXPECT_EQ(a.pressure, f.p);
  EXPECT_EQ(a.void_fraction, f.eps);
  const Snapshot b = r.read_snapshot(1);
  EXPECT_EQ(b.particle_count(), 0u);
  EXPECT_FALSE(b.has_fluid);
  EXPECT_EQ(r.read_summary().pore_volume_ratio, 0.25);
  EXPECT_THROW(r.read_snapshot(2), InputError);
}

herr_t check_units(hid_t obj, const char* name, const H5O_info_t* info, void* missing) {
  if (info->type == H5O_TYPE_DATASET && H5Aexists_by_name(obj, name, "units", H5P_DEFAULT) <= 0)
    static_cast<std::vector<std::string>*>(missing)->push_back(name);
  return 0;
}

TEST_F(ResultsFile, EveryDatasetHasUnitsAndTheContractPaths) {
  const auto out = dir_ / "run.h5";
  write_sample(out);
  H5::H5File file(out.string(), H5F_ACC_RDONLY);
  std::vector<std::string> missing;
  H5Ovisit(file.getId(), H5_INDEX_NAME, H5_ITER_NATIVE, check_units, &missing);
  EXPECT_TRUE(missing.empty()) << missing.front();
  for (const char* path :
       {"/series/time_s", "/series/injected", "/series/settled", "/series/exited",
        "/series/bank_height_m", "/series/pore_volume_ratio", "/snapshots/0/particles/position",
        "/snapshots/0/particles/velocity", "/snapshots/0/particles/radius",
        "/snapshots/0/particles/age_s", "/snapshots/0/particles/cluster",
        "/snapshots/0/particles/connectivity", "/snapshots/0/fluid/velocity",
        "/snapshots/0/fluid/pressure", "/snapshots/0/fluid/void_fraction"})
    EXPECT_TRUE(file.nameExists(path)) << path;
  EXPECT_EQ(h5::read_string_attribute(file.openDataSet("/snapshots/0/fluid/pressure"), "units"),
            "Pa");
  const auto summary_text = h5::read_string_attribute(file.openGroup("/summary"), "json");
  EXPECT_NE(summary_text.find("\"schema\":\"fracopt.summary/1\""), std::string::npos);
}

TEST_F(ResultsFile, FinalNameAppearsOnlyAtClose) {
  const auto out = dir_ / "run.h5";
  {
    ResultsWriter w(out, kDesign, "fracopt.design/1", kGrid);
    w.append_series({0.1, 1, 0, 0, 0.0, 0.0});
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(fs::exists(partial_path(out)));
    w.write_summary(summary());
    EXPECT_FALSE(fs::exists(out));
    w.close();
  }
  EXPECT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(dir_ / "run.xmf"));
  EXPECT_FALSE(fs::exists(partial_path(out)));
  EXPECT_FALSE(fs::exists(partial_path(dir_ / "run.xmf")));
}

TEST_F(ResultsFile, AbandonedWriterLeavesOnlyThePartialFile) {
  const auto out = dir_ / "crash.h5";
  {
    ResultsWriter w(out, kDesign, "fracopt.design/1", kGrid);
    w.append_series({0.1, 1, 0, 0, 0.0, 0.0});
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir_ / "crash.xmf"));
  EXPECT_TRUE(fs::exists(partial_path(out)));
}

TEST_F(ResultsFile, WriterRefusesMisuse) {
  ResultsWriter w(dir_ / "x.h5", kDesign, "fracopt.design/1", kGrid);
  EXPECT_THROW(w.close(), std::logic_error);  // no summary yet
  w.append_series({0.1, 1, 0, 0, 0.0, 0.0});
  EXPECT_THROW(w.append_series({0.1, 1, 0, 0, 0.0, 0.0}), std::invalid_argument);
  Particles p(3);
  p.r.pop_back();
  EXPECT_THROW(w.write_snapshot(0.5, p.view()), std::invalid_argument);
  const Particles ok(3);
  std::vector<double> short_field(2);
  const FluidSnapshotView bad{short_field, short_field, short_field, short_field, short_field};
  EXPECT_THROW(w.write_snapshot(0.5, ok.view(), &bad), std::invalid_argument);
  EXPECT_EQ(w.snapshot_count(), 0u);
}

std::string input_error(const fs::path& p) {
  try {
    ResultsReader r(p);
    r.read_summary();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(ResultsFile, ReaderNamesWhatIsWrongWithAFile) {
  EXPECT_NE(input_error(dir_ / "none.h5").find("no such results file"), std::string::npos);

  std::ofstream(dir_ / "text.h5") << "this is not HDF5\n";
  EXPECT_NE(input_error(dir_ / "text.h5").find("not an HDF5 file"), std::string::npos);

  const auto good = dir_ / "good.h5";
  write_sample(good);
  const auto size = fs::file_size(good);
  std::ifstream in(good, std::ios::binary);
  std::vector<char> bytes(size / 2);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::ofstream(dir_ / "cut.h5", std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_NE(input_error(dir_ / "cut.h5").find("truncated or damaged"), std::string::npos);

  create_hdf5_file(std::string(dir_ / "plain.h5")).close();
  EXPECT_NE(input_error(dir_ / "plain.h5").find("not a fracopt results file"), std::string::npos);

  // HDF5's default, older format: refused before HDF5 parses it, with the conversion command.
  H5::H5File(std::string(dir_ / "old.h5"), H5F_ACC_TRUNC).close();
  EXPECT_EQ(superblock_version(dir_ / "old.h5"), 0);
  const auto old = input_error(dir_ / "old.h5");
  EXPECT_NE(old.find("superblock version 0"), std::string::npos) << old;
  EXPECT_NE(old.find("h5repack --low=2 --high=2 " + (dir_ / "old.h5").string()), std::string::npos)
      << old;

  {
    H5::H5File other = create_hdf5_file(std::string(dir_ / "other.h5"));
    h5::write_string_attribute(other, "schema", "fracopt.results/9");
  }
  const auto e = input_error(dir_ / "other.h5");
  EXPECT_NE(e.find("fracopt.results/1"), std::string::npos);
  EXPECT_NE(e.find("fracopt.results/9"), std::string::npos);

  {
    H5::H5File f(std::string(good), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/summary");
    h5::write_string_attribute(g, "json", R"({"schema": "fracopt.summary/2"})");
  }
  EXPECT_NE(input_error(good).find("fracopt.summary/2"), std::string::npos);
}

// Inputs the fuzzer found (tests/fuzz/hdf5-inputs/): damaged files on which HDF5 itself
// misbehaves must still end in an InputError from every reader, never another exception. They
// are in HDF5's older format, which the readers now refuse before HDF5 sees it (the first test);
// the others read them past that gate (OldFormat::accept) to pin the checks behind it, which
// still guard what the 1.10 format leaves unchecksummed (global heaps, raw data, extents).
constexpr auto kOld = OldFormat::accept;

TEST_F(ResultsFile, OldFormatInputsAreRefusedBeforeHdf5ReadsThem) {
  int n = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs")) {
    ++n;
    EXPECT_EQ(superblock_version(entry.path()), 0) << entry.path();
    for (int reader = 0; reader < 2; ++reader) {
      try {
        if (reader == 0)
          (void)read_optimize_results(entry.path());
        else
          (void)ResultsReader(entry.path());
        ADD_FAILURE() << entry.path() << ": no InputError";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("superblock version 0"), std::string::npos)
            << e.what();
      }
    }
  }
  EXPECT_EQ(n, 8);
}

TEST_F(ResultsFile, DamagedAttributeHeaderIsInputError) {
  const fs::path file =
      fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs/attribute-name-overread.h5";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_THROW(read_optimize_results(file, kOld), InputError);
  EXPECT_THROW(
      {
        const ResultsReader r(file, kOld);
        r.read_design_json();
        r.read_summary();
        r.read_series();
      },
      InputError);
}

// Found by fuzz_results: a damaged global heap collection (where HDF5 keeps variable-length
// strings) made HDF5 1.10's H5HG_read copy an object of 2e11 bytes (a SEGV in memcpy), and a
// free-space object of size 0 made its collection walk loop forever. io::check_global_heaps
// refuses both before HDF5 reads them, naming the byte offset.
TEST_F(ResultsFile, DamagedGlobalHeapIsInputErrorNotACrashOrAHang) {
  for (const char* name : {"global-heap-overread.h5", "global-heap-hang.h5"}) {
    const fs::path file = fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs" / name;
    ASSERT_TRUE(fs::exists(file)) << file;
    for (int reader = 0; reader < 2; ++reader) {
      try {
        if (reader == 0)
          (void)read_optimize_results(file, kOld);
        else
          (void)ResultsReader(file, kOld);
        ADD_FAILURE() << name << ": no InputError";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("damaged HDF5 global heap"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      }
    }
  }
}

// Found by fuzz_results: a variable-length string attribute whose heap reference HDF5 reads as a
// null pointer; H5::Attribute::read then called strlen on it (a SEGV).
TEST_F(ResultsFile, NullVariableLengthStringIsInputError) {
  const fs::path file = fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs/null-vlen-string.h5";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_THROW(
      {
        const ResultsReader r(file, kOld);
        r.read_summary();
      },
      InputError);
}

// Found by fuzz_results: a damaged metadata entry whose size field claims 154 GB; HDF5's cache
// (H5C_protect) mallocs that much before reading it. Where malloc refuses, HDF5 reports an error
// and the reader must turn it into an InputError. Under ASan that needs
// allocator_may_return_null=1 (scripts/test-sanitize sets it): ASan's default aborts instead.
TEST_F(ResultsFile, MetadataEntryClaimingHugeSizeIsInputError) {
#if defined(__SANITIZE_ADDRESS__)
  const char* asan = std::getenv("ASAN_OPTIONS");
  if (asan == nullptr || std::string(asan).find("allocator_may_return_null=1") == std::string::npos)
    GTEST_SKIP() << "ASan aborts on HDF5's 154 GB malloc unless ASAN_OPTIONS has "
                    "allocator_may_return_null=1 (scripts/test-sanitize sets it)";
#endif
  const fs::path file =
      fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs/huge-metadata-entry.h5";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_THROW((void)read_optimize_results(file, kOld), InputError);
  EXPECT_THROW(
      {
        const ResultsReader r(file, kOld);
        r.read_design_json();
        r.read_summary();
        r.read_series();
        r.read_grid();
      },
      InputError);
}

// Found by fuzz_results: a row of /evaluations whose variable-length string names object
// 0x9a000021 of a collection holding 40; HDF5 1.10's H5HG_read indexed past the collection's
// objects (a SEGV). fracopt reads the stored heap ID itself and refuses it (read_heap_strings).
TEST_F(ResultsFile, HeapIdPastItsCollectionIsInputErrorNotACrash) {
  const fs::path file =
      fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs/heap-index-past-collection.h5";
  ASSERT_TRUE(fs::exists(file));
  try {
    (void)read_optimize_results(file, kOld);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("which it does not hold"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

// Found by fuzz_results: a null heap reference with a length of 0x36000000 bytes; HDF5 allocated
// that much before finding nothing to read (an out-of-memory report under the fuzzer).
TEST_F(ResultsFile, NullStringWithALengthIsInputError) {
  const fs::path file =
      fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs/null-string-with-length.h5";
  ASSERT_TRUE(fs::exists(file));
  for (int reader = 0; reader < 2; ++reader) {
    try {
      if (reader == 0) {
        (void)read_optimize_results(file, kOld);
      } else {
        const ResultsReader r(file, kOld);
        (void)r.read_summary();
      }
      ADD_FAILURE() << "no InputError from reader " << reader;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  }
}

// The same damage in a string attribute: the heap ID's object index moved past the
// collection's objects (found in the bytes by the string's length and the collection's address).
// In HDF5's older format nothing but fracopt's own check stands in the way; in the 1.10 format
// the attribute sits in a checksummed object header, and HDF5 refuses the changed header first.
TEST_F(ResultsFile, AttributeHeapIdPastItsCollectionIsInputError) {
  const std::string text = "a string attribute of 37 bytes, say..";
  const auto damaged = [&](bool old_format) {
    const auto file = dir_ / (old_format ? "attr-old.h5" : "attr.h5");
    {
      H5::H5File f =
          old_format ? H5::H5File(file.string(), H5F_ACC_TRUNC) : create_hdf5_file(file.string());
      h5::write_string_attribute(f, "note", text);
    }
    EXPECT_EQ(superblock_version(file), old_format ? 0 : kRequiredSuperblockVersion);
    EXPECT_EQ(h5::read_string_attribute(H5::H5File(file.string(), H5F_ACC_RDONLY), "note"), text);
    std::string bytes;
    {
      std::ifstream in(file, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const auto gcol = bytes.find("GCOL");
    EXPECT_NE(gcol, std::string::npos);
    std::string id(12, '\0');  // length (4 bytes), then the collection's address (8), little-endian
    for (int i = 0; i < 4; ++i) id[i] = static_cast<char>((text.size() >> (8 * i)) & 0xff);
    for (int i = 0; i < 8; ++i) id[4 + i] = static_cast<char>((gcol >> (8 * i)) & 0xff);
    const auto at = bytes.find(id);
    EXPECT_NE(at, std::string::npos) << "the attribute's heap ID";
    if (at != std::string::npos) bytes[at + 12 + 2] = '\x7f';  // object index 1 -> 0x7f0001
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    return file;
  };
  const auto old_file = damaged(true);
  try {
    (void)h5::read_string_attribute(H5::H5File(old_file.string(), H5F_ACC_RDONLY), "note");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("attribute note"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("which it does not hold"), std::string::npos) << e.what();
  }
  const auto file = damaged(false);
  EXPECT_THROW((void)h5::read_string_attribute(H5::H5File(file.string(), H5F_ACC_RDONLY), "note"),
               H5::Exception);
}

// One byte of a written file damaged at a time, at about 1 500 offsets spread over the whole
// file: every reader either reads it (the byte was raw data) or gives an InputError, never
// another exception or a crash. HDF5's checksums refuse damaged metadata before it is decoded,
// fracopt's checks the global heaps and extents. The fuzzer's question, asked deterministically
// in the regular suite (under ASan too, in the sanitizer leg).
TEST_F(ResultsFile, DamageAnywhereInAWrittenFileIsAnInputErrorOrReadsBack) {
  const auto good = dir_ / "good.h5";
  write_sample(good);
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 4096u);
  const auto damaged = dir_ / "damaged.h5";
  std::size_t read = 0, refused = 0;
  // Counts the outcome of one reader on the damaged copy; anything but an InputError fails.
  const auto outcome = [&](std::size_t k, const auto& read_it) {
    try {
      read_it();
      ++read;
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "byte " << k << ": not an InputError: " << e.what();
    } catch (...) {
      ADD_FAILURE() << "byte " << k << ": not an InputError";
    }
  };
  // An odd stride, so that the offsets fall on every byte position within a word.
  const std::size_t stride = bytes.size() / 1500 | 1;
  for (std::size_t k = 0; k < bytes.size(); k += stride) {
    std::string b = bytes;
    b[k] = static_cast<char>(b[k] ^ 0x5a);
    std::ofstream(damaged, std::ios::binary | std::ios::trunc) << b;
    outcome(k, [&] {
      const ResultsReader r(damaged);
      (void)r.read_design_json();
      (void)r.read_summary();
      (void)r.read_series();
      (void)r.read_grid();
      for (std::size_t s = 0; s < r.snapshot_count(); ++s) (void)r.read_snapshot(s);
    });
    outcome(k, [&] { (void)read_optimize_results(damaged); });
  }
  // Both outcomes occur: the sample reaches the metadata and the raw data.
  EXPECT_GT(read, 0u);
  EXPECT_GT(refused, 0u);
  std::cout << bytes.size() << " bytes, " << (bytes.size() + stride - 1) / stride
            << " damaged copies, two readers each: " << read << " read back, " << refused
            << " refused\n";
}

// A results file fracopt wrote passes the check: its collections tile exactly.
TEST_F(ResultsFile, GlobalHeapsOfAWrittenFilePassTheCheck) {
  const fs::path file = fs::path(FRACOPT_SOURCE_DIR) / "reports/well-x-stage/optimize.h5";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_NO_THROW(check_global_heaps(file));
  EXPECT_NO_THROW((void)read_optimize_results(file));
}

// Found by fuzz_results: a snapshot dataset whose damaged header claims 2^47 values used to end
// the reader with bad_alloc (exit 1).
TEST_F(ResultsFile, DatasetClaimingMoreThanTheFileHoldsIsInputError) {
  const fs::path file = fs::path(FRACOPT_SOURCE_DIR) / "tests/fuzz/hdf5-inputs/huge-dataspace.h5";
  EXPECT_THROW(
      {
        const ResultsReader r(file, kOld);
        for (std::size_t k = 0; k < r.snapshot_count(); ++k) r.read_snapshot(k);
        r.read_series();
        r.read_grid();
      },
      InputError);
}

// A summary stored in the results file is read like a summary file: its text's defects are
// reported at "<file>:/summary:<line>:<column>".
TEST_F(ResultsFile, StoredSummaryTextDefectsHaveAPosition) {
  const auto good = dir_ / "good.h5";
  write_sample(good);
  {
    H5::H5File f(std::string(good), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/summary");
    h5::write_string_attribute(g, "json", R"({"schema": "fracopt.summary/1", "x": 1e999})");
  }
  const auto e = input_error(good);
  EXPECT_NE(e.find(good.string() + ":/summary:1:38: number 1e999 overflows a double"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace fracopt::io
