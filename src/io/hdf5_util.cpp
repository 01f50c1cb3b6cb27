#include "fracopt/io/hdf5_util.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "fracopt/design/errors.hpp"

namespace fracopt::io::h5 {
namespace {

void replace_attribute_slot(H5::H5Object& object, const std::string& name) {
  if (object.attrExists(name)) object.removeAttr(name);
}

template <class T>
void write_array_attribute(H5::H5Object& object, const std::string& name, std::span<const T> v,
                           const H5::PredType& type) {
  replace_attribute_slot(object, name);
  const hsize_t n = v.size();
  H5::DataSpace space(1, &n);
  object.createAttribute(name, type, space).write(type, v.data());
}

// A damaged header can claim any extent; allocating it would end the reader with bad_alloc (or
// worse) instead of naming the damage. What the file stores bounds what can be read.
void check_claimed_size(std::size_t count, std::size_t value_size, hsize_t stored,
                        const std::string& name) {
  if (count > 0 && count > stored / value_size) {
    throw H5::DataSetIException(name, "claims " + std::to_string(count) +
                                          " values but the file holds " + std::to_string(stored) +
                                          " bytes for it");
  }
}

template <class T>
std::vector<T> read_array_attribute(const H5::H5Object& object, const std::string& name,
                                    const H5::PredType& type) {
  const H5::Attribute a = object.openAttribute(name);
  const H5::DataSpace space = a.getSpace();
  const auto n = static_cast<std::size_t>(space.getSimpleExtentNpoints());
  check_claimed_size(n, sizeof(T), a.getStorageSize(), name);
  std::vector<T> out(n);
  if (!out.empty()) a.read(type, out.data());
  return out;
}

template <class T>
void write_any(H5::Group& group, const std::string& name, std::span<const hsize_t> dims,
               std::span<const T> data, const std::string& units, const H5::PredType& file_type,
               const H5::PredType& mem_type) {
  hsize_t count = 1;
  for (const auto d : dims) count *= d;
  if (count != data.size())
    throw std::invalid_argument("h5::write_dataset: " + name + ": size mismatch");
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DataSet ds = group.createDataSet(name, file_type, space);
  if (count > 0) ds.write(data.data(), mem_type);
  write_string_attribute(ds, "units", units);
  // Closing flushes the data; a failure there (a full disk) must throw, which ~DataSet cannot.
  ds.close();
}

template <class T>
std::vector<T> read_any(const H5::Group& group, const std::string& name, std::vector<hsize_t>* dims,
                        const H5::PredType& mem_type) {
  const H5::DataSet ds = group.openDataSet(name);
  const H5::DataSpace space = ds.getSpace();
  std::vector<hsize_t> d(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(d.data());
  const auto n = static_cast<std::size_t>(space.getSimpleExtentNpoints());
  check_claimed_size(n, sizeof(T), ds.getStorageSize(), name);
  std::vector<T> out(n);
  if (!out.empty()) ds.read(out.data(), mem_type);
  if (dims) *dims = std::move(d);
  return out;
}

}  // namespace

void write_string_attribute(H5::H5Object& object, const std::string& name,
                            const std::string& value) {
  replace_attribute_slot(object, name);
  const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

std::string read_string_attribute(const H5::H5Object& object, const std::string& name) {
  const H5::Attribute a = object.openAttribute(name);
  std::string value;
  a.read(a.getStrType(), value);
  return value;
}

void write_double_attribute(H5::H5Object& object, const std::string& name,
                            std::span<const double> values) {
  write_array_attribute(object, name, values, H5::PredType::NATIVE_DOUBLE);
}

void write_uint64_attribute(H5::H5Object& object, const std::string& name,
                            std::span<const std::uint64_t> values) {
  write_array_attribute(object, name, values, H5::PredType::NATIVE_UINT64);
}

std::vector<double> read_double_attribute(const H5::H5Object& object, const std::string& name) {
  return read_array_attribute<double>(object, name, H5::PredType::NATIVE_DOUBLE);
}

std::vector<std::uint64_t> read_uint64_attribute(const H5::H5Object& object,
                                                 const std::string& name) {
  return read_array_attribute<std::uint64_t>(object, name, H5::PredType::NATIVE_UINT64);
}

void write_dataset(H5::Group& group, const std::string& name, std::span<const hsize_t> dims,
                   std::span<const double> data, const std::string& units) {
  write_any(group, name, dims, data, units, H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE);
}

void write_dataset(H5::Group& group, const std::string& name, std::span<const hsize_t> dims,
                   std::span<const std::int32_t> data, const std::string& units) {
  write_any(group, name, dims, data, units, H5::PredType::STD_I32LE, H5::PredType::NATIVE_INT32);
}

std::vector<double> read_doubles(const H5::Group& group, const std::string& name,
                                 std::vector<hsize_t>* dims) {
  return read_any<double>(group, name, dims, H5::PredType::NATIVE_DOUBLE);
}

std::vector<std::int32_t> read_int32s(const H5::Group& group, const std::string& name,
                                      std::vector<hsize_t>* dims) {
  return read_any<std::int32_t>(group, name, dims, H5::PredType::NATIVE_INT32);
}

std::vector<std::uint64_t> read_uint64s(const H5::Group& group, const std::string& name,
                                        std::vector<hsize_t>* dims) {
  return read_any<std::uint64_t>(group, name, dims, H5::PredType::NATIVE_UINT64);
}

void check_global_heaps(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto u64 = [&](std::size_t at) {
    std::uint64_t v = 0;
    std::memcpy(&v, b.data() + at, 8);  // little-endian files and hosts (fracopt writes them)
    return v;
  };
  const auto u16 = [&](std::size_t at) {
    std::uint16_t v = 0;
    std::memcpy(&v, b.data() + at, 2);
    return v;
  };
  const auto bad = [&](std::size_t at, const std::string& what) {
    throw InputError(path + ": global heap collection at byte " + std::to_string(at) + ": " + what +
                     " (damaged file)");
  };
  // A collection (HDF5 file format, "Global Heap"): "GCOL", version 1, 3 reserved zero bytes,
  // the collection size (8 bytes, >= 4096, header included), then objects: index (2), reference
  // count (2), 4 reserved, size (8), the data padded to 8 bytes; index 0 is the free space, last.
  constexpr std::size_t kHeader = 16, kObject = 16, kMinSize = 4096;
  for (std::size_t at = b.find("GCOL"); at != std::string::npos; at = b.find("GCOL", at + 1)) {
    if (at + kHeader > b.size() || b[at + 4] != 1 || b[at + 5] != 0 || b[at + 6] != 0 ||
        b[at + 7] != 0)
      continue;  // not a collection header: the bytes happen to spell GCOL
    const std::uint64_t size = u64(at + 8);
    if (size < kMinSize || size > b.size() - at)
      bad(at, "its size " + std::to_string(size) + " does not fit the file's " +
                  std::to_string(b.size()) + " bytes; expected 4096 or more, inside the file");
    const std::size_t end = at + size;
    for (std::size_t p = at + kHeader; p + kObject <= end;) {
      const std::uint16_t index = u16(p);
      const std::uint64_t n = u64(p + 8);
      if (index == 0) {
        if (n > end - p)
          bad(at, "its free space claims " + std::to_string(n) + " bytes, " +
                      std::to_string(end - p) + " are left; expected the rest of the collection");
        break;
      }
      const std::uint64_t room = end - p - kObject;
      if (n > room || ((n + 7) & ~std::uint64_t{7}) > room)
        bad(at, "object " + std::to_string(index) + " claims " + std::to_string(n) +
                    " bytes, the collection holds " + std::to_string(room) +
                    " more; expected an object inside its collection");
      p += kObject + ((n + 7) & ~std::uint64_t{7});
    }
  }
}

}  // namespace fracopt::io::h5
