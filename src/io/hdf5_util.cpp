#include "fracopt/io/hdf5_util.hpp"

#include <cstring>
#include <mutex>
#include <stdexcept>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/global_heap_check.hpp"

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

// Reading a variable-length string into this opaque type goes through keep_heap_reference, so
// the buffer receives the value as the file stores it (length, heap ID) and HDF5 reads no heap.
constexpr const char* kHeapReferenceTag = "fracopt: a variable-length value as stored";

herr_t keep_heap_reference(hid_t src, hid_t dst, H5T_cdata_t* cdata, size_t, size_t, size_t, void*,
                           void*, hid_t) {
  if (cdata->command != H5T_CONV_INIT) return 0;  // the bytes stay as they are
  if (H5Tis_variable_str(src) <= 0 || H5Tget_class(dst) != H5T_OPAQUE ||
      H5Tget_size(src) != H5Tget_size(dst))
    return -1;
  char* tag = H5Tget_tag(dst);
  const bool ours = tag && std::strcmp(tag, kHeapReferenceTag) == 0;
  H5free_memory(tag);
  return ours ? 0 : -1;
}

// The stored form's size: a 4-byte length, the file's address size, a 4-byte object index.
std::size_t address_size(hid_t object) {
  std::size_t addr = 8, len = 8;
  const hid_t file = H5Iget_file_id(object);
  if (file >= 0) {
    const hid_t fcpl = H5Fget_create_plist(file);
    if (fcpl >= 0) {
      H5Pget_sizes(fcpl, &addr, &len);
      H5Pclose(fcpl);
    }
    H5Fclose(file);
  }
  return addr;
}

// An opaque type of the stored form's size, with the conversion registered (once per process).
class StoredForm {
 public:
  explicit StoredForm(hid_t object) : addr_(address_size(object)) {
    static std::once_flag registered;
    std::call_once(registered, [] {
      const H5::StrType text(H5::PredType::C_S1, H5T_VARIABLE);
      const hid_t opaque = H5Tcreate(H5T_OPAQUE, 16);
      H5Tset_tag(opaque, kHeapReferenceTag);
      H5Tregister(H5T_PERS_SOFT, "fracopt_keep_heap_reference", text.getId(), opaque,
                  keep_heap_reference);
      H5Tclose(opaque);
    });
    id_ = H5Tcreate(H5T_OPAQUE, size());
    H5Tset_tag(id_, kHeapReferenceTag);
  }
  ~StoredForm() { H5Tclose(id_); }
  StoredForm(const StoredForm&) = delete;
  StoredForm& operator=(const StoredForm&) = delete;
  hid_t id() const { return id_; }
  std::size_t size() const { return 8 + addr_; }
  HeapReference parse(const unsigned char* p) const {
    const auto le = [](const unsigned char* q, std::size_t n) {
      std::uint64_t v = 0;
      for (std::size_t i = n; i-- > 0;) v = (v << 8) | q[i];
      return v;
    };
    return {le(p, 4), le(p + 4, addr_), le(p + 4 + addr_, 4)};
  }

 private:
  std::size_t addr_;
  hid_t id_ = -1;
};

std::string file_name(hid_t object) {
  const ssize_t n = H5Fget_name(object, nullptr, 0);
  if (n <= 0) return {};
  std::string name(static_cast<std::size_t>(n) + 1, '\0');
  H5Fget_name(object, name.data(), name.size());
  name.resize(static_cast<std::size_t>(n));
  return name;
}

}  // namespace

std::vector<std::string> read_string_member(const H5::DataSet& ds, const std::string& member,
                                            const std::string& where) {
  const H5::DataSpace space = ds.getSpace();
  const auto n = static_cast<std::size_t>(space.getSimpleExtentNpoints());
  if (n == 0) return {};
  const StoredForm form(ds.getId());
  check_claimed_size(n, form.size(), ds.getStorageSize(), where);
  const hid_t row = H5Tcreate(H5T_COMPOUND, form.size());
  H5Tinsert(row, member.c_str(), 0, form.id());
  std::vector<unsigned char> raw(n * form.size());
  const herr_t status = H5Dread(ds.getId(), row, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data());
  H5Tclose(row);
  if (status < 0) throw H5::DataSetIException(where, "its stored form cannot be read");
  std::vector<HeapReference> refs;
  for (std::size_t i = 0; i < n; ++i) refs.push_back(form.parse(raw.data() + i * form.size()));
  std::vector<std::string> out;
  for (auto& v : read_heap_strings(file_name(ds.getId()), refs, where))
    out.push_back(v ? std::move(*v) : std::string());
  return out;
}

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
  if (a.getSpace().getSimpleExtentNpoints() != 1)
    throw H5::AttributeIException("read_string_attribute", "not a single string");
  // Not H5Aread into a char*: HDF5 would dereference the heap ID unchecked (see read_heap_strings),
  // and H5::Attribute::read calls strlen on the null pointer of a null string.
  const StoredForm form(a.getId());
  check_claimed_size(1, form.size(), a.getStorageSize(), name);
  std::vector<unsigned char> raw(form.size());
  if (H5Aread(a.getId(), form.id(), raw.data()) < 0)
    throw H5::AttributeIException("read_string_attribute", "its stored form cannot be read");
  auto v = read_heap_strings(file_name(a.getId()), {form.parse(raw.data())}, "attribute " + name);
  if (!v.front())
    throw H5::AttributeIException("read_string_attribute", "a null variable-length string");
  return std::move(*v.front());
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
