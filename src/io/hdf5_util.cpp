#include "fracopt/io/hdf5_util.hpp"

#include <stdexcept>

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
  const H5::StrType type = a.getStrType();
  std::string value;
  if (!type.isVariableStr()) {
    a.read(type, value);
    return value;
  }
  // H5::Attribute::read calls strlen on the pointer HDF5 hands back, which is null for a damaged
  // heap reference (found by fuzz_results): read the pointer here and check it.
  if (a.getSpace().getSimpleExtentNpoints() != 1)
    throw H5::AttributeIException("read_string_attribute", "not a single string");
  char* text = nullptr;
  if (H5Aread(a.getId(), type.getId(), &text) < 0)
    throw H5::AttributeIException("read_string_attribute", "H5Aread failed");
  if (!text)
    throw H5::AttributeIException("read_string_attribute", "a null variable-length string");
  value = text;
  H5free_memory(text);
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

}  // namespace fracopt::io::h5
