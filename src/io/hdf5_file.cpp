#include "fracopt/io/hdf5_file.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <system_error>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/global_heap_check.hpp"

namespace fracopt::io {
namespace {

H5::FileAccPropList pinned_format() {
  H5::FileAccPropList fapl;
  // Low and high both 1.10: the low bound is what brings the checksummed structures, the high
  // one keeps a later HDF5 from writing a format 1.10.8 cannot read.
  fapl.setLibverBounds(H5F_LIBVER_V110, H5F_LIBVER_V110);
  return fapl;
}

}  // namespace

H5::H5File create_hdf5_file(const std::string& path) {
  return H5::H5File(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, pinned_format());
}

H5::H5File open_hdf5_file_for_append(const std::string& path) {
  H5::FileAccPropList fapl = pinned_format();
  // The 1.10 superblock marks a file open for writing until it is closed, and HDF5 refuses to
  // open a marked file again; a file appended to is one a killed run left behind, so clear the
  // mark as h5clear does (HDF5's registered "clear_status_flags" access property). A writer
  // that is still alive keeps its lock on the file, and HDF5's open fails on that instead.
  hbool_t clear = true;
  (void)H5Pset(fapl.getId(), "clear_status_flags", &clear);
  return H5::H5File(path, H5F_ACC_RDWR, H5::FileCreatPropList::DEFAULT, fapl);
}

int superblock_version(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return -1;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return -1;
  // Where HDF5 looks (H5FD_locate_signature): byte 0, then 512 and each power of two after it.
  for (std::uintmax_t at = 0; at + kHdf5Signature.size() + 1 <= size; at = at == 0 ? 512 : 2 * at) {
    std::array<char, kHdf5Signature.size() + 1> head{};
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(head.data(), static_cast<std::streamsize>(head.size()))) return -1;
    if (std::memcmp(head.data(), kHdf5Signature.data(), kHdf5Signature.size()) == 0)
      return static_cast<unsigned char>(head.back());
  }
  return -1;
}

H5::H5File open_results_file(const std::filesystem::path& path, OldFormat old) {
  const std::string name = path.string();
  H5::Exception::dontPrint();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(name + ": no such results file");
  const int version = superblock_version(path);
  if (version < 0) throw InputError(name + ": not an HDF5 file");
  if (version < kRequiredSuperblockVersion && old == OldFormat::refuse) {
    throw InputError(
        name + ": HDF5 superblock version " + std::to_string(version) + ", the format before " +
        "HDF5 1.10, whose metadata has no checksums (HDF5 1.10.8 can crash on a damaged one); " +
        "expected version " + std::to_string(kRequiredSuperblockVersion) +
        ", as fracopt writes it. Convert the file: h5repack --low=2 --high=2 " + name +
        " NEW.h5 (Debian package hdf5-tools)");
  }
  check_global_heaps(path);  // HDF5 would crash or hang on a damaged one
  try {
    return H5::H5File(name, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    throw InputError(name +
                     ": cannot open the HDF5 file (truncated or damaged?): " + e.getDetailMsg());
  }
}

}  // namespace fracopt::io
