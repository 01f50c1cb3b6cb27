#pragma once
/// @file
/// @brief Small HDF5 C++ helpers shared by the io writers and readers: string attributes
/// (variable length, so large JSON fits), numeric array attributes, datasets with a `units`
/// attribute.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <H5Cpp.h>

namespace fracopt::io::h5 {

/// @brief Write (or replace) a variable-length string attribute.
void write_string_attribute(H5::H5Object& object, const std::string& name,
                            const std::string& value);
/// @brief Read a string attribute (variable or fixed length). A variable-length one is read by
/// fracopt from its checked heap reference (io::read_heap_strings), never by HDF5's conversion;
/// a null one is an error.
std::string read_string_attribute(const H5::H5Object& object, const std::string& name);

/// @brief Every row's member `member` (a variable-length string) of a 1-D compound dataset, read
/// the same way; a null value reads as "".
std::vector<std::string> read_string_member(const H5::DataSet& ds, const std::string& member,
                                            const std::string& where);

/// @brief Write (or replace) a 1-D double attribute.
void write_double_attribute(H5::H5Object& object, const std::string& name,
                            std::span<const double> values);
/// @brief Write (or replace) a 1-D uint64 attribute.
void write_uint64_attribute(H5::H5Object& object, const std::string& name,
                            std::span<const std::uint64_t> values);
/// @brief Read a 1-D numeric attribute as double.
std::vector<double> read_double_attribute(const H5::H5Object& object, const std::string& name);
/// @brief Read a 1-D numeric attribute as uint64.
std::vector<std::uint64_t> read_uint64_attribute(const H5::H5Object& object,
                                                 const std::string& name);

/// @brief Create a contiguous dataset of shape `dims` (1-D or 2-D), write `data` (row-major,
/// product of dims values) and attach `units`.
void write_dataset(H5::Group& group, const std::string& name, std::span<const hsize_t> dims,
                   std::span<const double> data, const std::string& units);
/// @brief The same for 32-bit integers.
void write_dataset(H5::Group& group, const std::string& name, std::span<const hsize_t> dims,
                   std::span<const std::int32_t> data, const std::string& units);

/// @brief Read a whole dataset as doubles / int32 / uint64 (row-major), with its dimensions.
std::vector<double> read_doubles(const H5::Group& group, const std::string& name,
                                 std::vector<hsize_t>* dims = nullptr);
std::vector<std::int32_t> read_int32s(const H5::Group& group, const std::string& name,
                                      std::vector<hsize_t>* dims = nullptr);
std::vector<std::uint64_t> read_uint64s(const H5::Group& group, const std::string& name,
                                        std::vector<hsize_t>* dims = nullptr);

}  // namespace fracopt::io::h5
