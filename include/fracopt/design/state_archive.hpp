#pragma once
/// @file
/// @brief The record stream of a simulation checkpoint (docs/robustness.md "Checkpoints").
///
/// A class with state lists its members once, in `template <class Ar> void checkpoint_fields(Ar&
/// ar)` (a member, or a free function found by ADL for a plain struct), one `ar("name", member)`
/// per member. The same list writes (StateWriter) and reads (StateReader) the state, so a member
/// added to the class and to that list is saved and restored; one left out of it is caught by the
/// resume-identity tests (tests/sim/checkpoint_test.cpp). `ar` takes scalars, enums, trivially
/// copyable structs (stored as their bytes), std::array and C arrays, std::vector / dem::Column /
/// std::string of trivially copyable values, vectors of anything it takes, std::mt19937_64, and
/// anything with its own checkpoint_fields.
///
/// One record: u16 name length, the name (scopes joined by '.'), u8 type, u32 value size, u64
/// value count, the values' bytes (little-endian, as in memory). The reader checks every record's
/// name, type, value size and count against what the list expects, and a count against the bytes
/// left before it allocates, and names the file, the record and the byte offset when they differ.
/// The envelope (magic, version, length, checksum) is io/checkpoint_file.hpp's.

#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "fracopt/design/errors.hpp"

namespace fracopt::state {

static_assert(std::endian::native == std::endian::little, "checkpoints are little-endian");

/// @brief The guard beside a checkpoint_fields list: `static_assert(SizeIs<sizeof(X), N>::value,
/// "...")` fails to compile once a member is added to X, with both sizes in the message, so the
/// one who adds it decides (a line in the list, or a comment there why not) and updates N.
/// Sizes are those of GCC and libstdc++ on x86-64, the builds that compile the engine.
template <std::size_t Actual, std::size_t Expected>
struct SizeIs {
  static constexpr bool value = Actual == Expected;
  static_assert(Actual == Expected, "a member was added: see the static_assert that uses this");
};

/// @brief What the values of a record are.
enum class Type : std::uint8_t {
  kBytes = 0,     ///< a trivially copyable struct, or a file's bytes
  kFloat = 1,     ///< IEEE float / double
  kSigned = 2,    ///< signed integer
  kUnsigned = 3,  ///< unsigned integer
  kChar = 4,      ///< text
  kBool = 5,
};

/// @brief The type's name in messages.
inline std::string type_name(Type t, std::uint64_t size) {
  const char* base = "bytes";
  switch (t) {
    case Type::kFloat:
      base = "f";
      break;
    case Type::kSigned:
      base = "i";
      break;
    case Type::kUnsigned:
      base = "u";
      break;
    case Type::kChar:
      return "text";
    case Type::kBool:
      return "bool";
    case Type::kBytes:
      return "struct of " + std::to_string(size) + " bytes";
  }
  return base + std::to_string(8 * size);
}

template <class T>
constexpr Type type_of() {
  if constexpr (std::is_same_v<T, bool>)
    return Type::kBool;
  else if constexpr (std::is_same_v<T, char>)
    return Type::kChar;
  else if constexpr (std::is_floating_point_v<T>)
    return Type::kFloat;
  else if constexpr (std::is_enum_v<T>)
    return type_of<std::underlying_type_t<T>>();
  else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>)
    return Type::kSigned;
  else if constexpr (std::is_integral_v<T>)
    return Type::kUnsigned;
  else
    return Type::kBytes;
}

/// @brief A 64-bit checksum of a byte stream, fed in pieces (the same value for any split).
class Checksum {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    total_ += n;
    while (n > 0 && fill_ > 0) {
      push_byte(*p++);
      --n;
    }
    while (n >= 8) {
      std::uint64_t w;
      std::memcpy(&w, p, 8);
      mix(w);
      p += 8;
      n -= 8;
    }
    while (n > 0) {
      push_byte(*p++);
      --n;
    }
  }
  std::uint64_t value() const {
    std::uint64_t h = h_;
    h ^= pending_ * 0x9E3779B97F4A7C15ull;
    h ^= total_;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
  }

 private:
  void push_byte(unsigned char b) {
    pending_ |= static_cast<std::uint64_t>(b) << (8 * fill_);
    if (++fill_ == 8) {
      mix(pending_);
      pending_ = 0;
      fill_ = 0;
    }
  }
  void mix(std::uint64_t w) {
    h_ ^= w * 0x87c37b91114253d5ull;
    h_ = ((h_ << 31) | (h_ >> 33)) * 0x4cf5ad432745937full + 0x52dce729ull;
  }
  std::uint64_t h_ = 0x243F6A8885A308D3ull;
  std::uint64_t pending_ = 0;
  int fill_ = 0;
  std::uint64_t total_ = 0;
};

/// @brief One record's header as stored.
struct RecordHeader {
  std::string name;
  Type type = Type::kBytes;
  std::uint32_t size = 0;
  std::uint64_t count = 0;
};

template <class T>
struct is_std_array : std::false_type {};
template <class T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};
template <class T>
struct is_std_vector : std::false_type {};
template <class T, class A>
struct is_std_vector<std::vector<T, A>> : std::true_type {};
template <class T>
struct is_mersenne : std::false_type {};
template <class U, std::size_t W, std::size_t N, std::size_t M, std::size_t R, U A, std::size_t Us,
          U D, std::size_t S, U B, std::size_t T, U C, std::size_t L, U F>
struct is_mersenne<std::mersenne_twister_engine<U, W, N, M, R, A, Us, D, S, B, T, C, L, F>>
    : std::true_type {};

/// @brief A contiguous, resizable array of trivially copyable values (std::vector, dem::Column,
/// std::string).
template <class C>
concept FlatArray = requires(C& c) {
  c.data();
  c.size();
  c.resize(std::size_t{});
}
&&std::is_trivially_copyable_v<std::remove_cvref_t<decltype(*std::declval<C&>().data())>>;

/// @brief What StateWriter and StateReader share: the scope prefix and the dispatch by type.
template <class Derived>
class Archive {
 public:
  /// @brief Store / load one member (see the file comment for what it takes).
  template <class T>
  void operator()(std::string_view name, T& v) {
    Derived& self = static_cast<Derived&>(*this);
    if constexpr (requires { v.checkpoint_fields(self); }) {
      Scope s(*this, name);
      v.checkpoint_fields(self);
    } else if constexpr (requires { checkpoint_fields(self, v); }) {
      Scope s(*this, name);
      checkpoint_fields(self, v);
    } else if constexpr (is_mersenne<T>::value) {
      std::string text;
      if constexpr (!Derived::loading()) {
        std::ostringstream out;
        out << v;
        text = out.str();
      }
      self.flat(name, text);
      if constexpr (Derived::loading()) {
        std::istringstream in(text);
        in >> v;
        if (!in) self.fail(name, "a random-number engine's state", "text that is not one");
      }
    } else if constexpr (std::is_array_v<T> || is_std_array<T>::value) {
      using E = std::remove_cvref_t<decltype(v[0])>;
      if constexpr (std::is_trivially_copyable_v<E> && !FlatArray<E>) {
        self.scalar(name, v);
      } else {
        for (std::size_t i = 0; i < std::size(v); ++i)
          (*this)(std::string(name) + "[" + std::to_string(i) + "]", v[i]);
      }
    } else if constexpr (FlatArray<T>) {
      self.flat(name, v);
    } else if constexpr (is_std_vector<T>::value) {
      std::uint64_t n = v.size();
      self.scalar(std::string(name) + ".size", n);
      if constexpr (Derived::loading()) self.check_count(name, n), v.resize(n);
      for (std::size_t i = 0; i < v.size(); ++i)
        (*this)(std::string(name) + "[" + std::to_string(i) + "]", v[i]);
    } else {
      static_assert(std::is_trivially_copyable_v<T>,
                    "give this type a checkpoint_fields, or store its members one by one");
      self.scalar(name, v);
    }
  }

  /// @brief A value kept for the record only (the thread count a run had): written, read back
  /// and not compared.
  template <class T>
  void note(std::string_view name, T value) {
    static_cast<Derived&>(*this).scalar(name, value);
  }

  /// @brief A value that must be the same on reading as on writing (a count, an identity):
  /// the writer stores `expected`, the reader fails with both values when they differ.
  template <class T>
  void same(std::string_view name, T expected, const char* what) {
    Derived& self = static_cast<Derived&>(*this);
    T stored = expected;
    if constexpr (FlatArray<T>)
      self.flat(name, stored);
    else
      self.scalar(name, stored);
    if constexpr (Derived::loading()) {
      if (stored != expected) {
        std::ostringstream e, f;
        // unary + so that a one-byte value prints as a number, not as a character
        e << what << " " << +expected;
        f << +stored;
        self.fail(name, e.str(), f.str());
      }
    }
  }

 protected:
  std::string full_name(std::string_view name) const {
    return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
  }
  struct Scope {
    Scope(Archive& a, std::string_view name) : a_(a), saved_(a.prefix_) {
      a.prefix_ = a.full_name(name);
    }
    ~Scope() { a_.prefix_ = std::move(saved_); }
    Archive& a_;
    std::string saved_;
  };
  std::string prefix_;
};

/// @brief Writes records to a FILE*, with a running checksum and byte count.
class StateWriter : public Archive<StateWriter> {
 public:
  /// @param path  the file's name in messages
  StateWriter(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}
  static constexpr bool loading() { return false; }

  template <class T>
  void scalar(std::string_view name, const T& v) {
    header(name, type_of<T>(), sizeof(T), 1);
    put(&v, sizeof(T));
  }
  template <class C>
  void flat(std::string_view name, const C& c) {
    using E = std::remove_cvref_t<decltype(*c.data())>;
    header(name, type_of<E>(), sizeof(E), c.size());
    if (c.size()) put(c.data(), c.size() * sizeof(E));
  }
  /// @brief A record of a file's bytes (the results file so far).
  void file_bytes(std::string_view name, const std::filesystem::path& source) {
    std::FILE* in = std::fopen(source.c_str(), "rb");
    if (!in) throw OutputError(source.string() + ": cannot read it into the checkpoint");
    std::error_code ec;
    const auto n = std::filesystem::file_size(source, ec);
    if (ec) {
      std::fclose(in);
      throw OutputError(source.string() + ": cannot read it into the checkpoint");
    }
    header(name, Type::kBytes, 1, n);
    std::vector<char> buf(1 << 20);
    std::uint64_t left = n;
    while (left > 0) {
      const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, buf.size()));
      if (std::fread(buf.data(), 1, want, in) != want) {
        std::fclose(in);
        throw OutputError(source.string() + ": read failed while copying it into the checkpoint");
      }
      put(buf.data(), want);
      left -= want;
    }
    std::fclose(in);
  }
  /// @brief Raw bytes outside any record (the envelope), not checksummed.
  void put_unsummed(const void* data, std::size_t n) {
    if (std::fwrite(data, 1, n, file_) != n) fail_write();
  }
  const Checksum& checksum() const { return sum_; }
  std::uint64_t payload_bytes() const { return bytes_; }

 private:
  void header(std::string_view name, Type t, std::uint32_t size, std::uint64_t count) {
    const std::string full = full_name(name);
    const auto len = static_cast<std::uint16_t>(full.size());
    put(&len, 2);
    put(full.data(), full.size());
    const auto type = static_cast<std::uint8_t>(t);
    put(&type, 1);
    put(&size, 4);
    put(&count, 8);
  }
  void put(const void* data, std::size_t n) {
    sum_.add(data, n);
    bytes_ += n;
    if (std::fwrite(data, 1, n, file_) != n) fail_write();
  }
  [[noreturn]] void fail_write() const {
    throw OutputError(path_ + ": write failed" +
                      (errno ? std::string(" (") + std::strerror(errno) + ")" : std::string()));
  }
  std::FILE* file_;
  std::string path_;
  Checksum sum_;
  std::uint64_t bytes_ = 0;
};

/// @brief Reads records from a FILE* positioned at the first one; `end` is the offset where the
/// payload ends. Every mismatch is an InputError naming the file, the record and the offset.
class StateReader : public Archive<StateReader> {
 public:
  StateReader(std::FILE* file, std::string path, std::uint64_t offset, std::uint64_t end)
      : file_(file), path_(std::move(path)), offset_(offset), end_(end) {}
  static constexpr bool loading() { return true; }

  template <class T>
  void scalar(std::string_view name, T& v) {
    expect(name, type_of<T>(), sizeof(T));
    if (rec_.count != 1) fail(name, "one value", std::to_string(rec_.count) + " values");
    get(&v, sizeof(T), name);
    if constexpr (std::is_same_v<T, bool>) {
      unsigned char b;
      std::memcpy(&b, &v, 1);
      if (b > 1) fail(name, "a bool (0 or 1)", std::to_string(b));
    }
  }
  template <class C>
  void flat(std::string_view name, C& c) {
    using E = std::remove_cvref_t<decltype(*c.data())>;
    expect(name, type_of<E>(), sizeof(E));
    check_count(name, rec_.count, sizeof(E));
    c.resize(static_cast<std::size_t>(rec_.count));
    if (rec_.count) get(c.data(), static_cast<std::size_t>(rec_.count) * sizeof(E), name);
  }
  /// @brief Copy a record of bytes into a new file at `target`.
  void file_bytes(std::string_view name, const std::filesystem::path& target) {
    expect(name, Type::kBytes, 1);
    check_count(name, rec_.count, 1);
    std::FILE* out = std::fopen(target.c_str(), "wb");
    if (!out) throw OutputError(target.string() + ": cannot create it from the checkpoint");
    std::vector<char> buf(1 << 20);
    std::uint64_t left = rec_.count;
    while (left > 0) {
      const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, buf.size()));
      get(buf.data(), want, name);
      if (std::fwrite(buf.data(), 1, want, out) != want) {
        std::fclose(out);
        throw OutputError(target.string() + ": write failed while restoring it");
      }
      left -= want;
    }
    if (std::fclose(out) != 0) throw OutputError(target.string() + ": write failed");
  }
  /// @brief Throws unless every record was read.
  void finish() const {
    if (offset_ != end_)
      throw InputError(path_ + ": at byte " + std::to_string(offset_) +
                       ": records left over after the last one this fracopt reads; expected the "
                       "end of the checkpoint (written by another fracopt?)");
  }
  /// @brief A count of values of `size` bytes: no more than the bytes left.
  void check_count(std::string_view name, std::uint64_t n, std::uint64_t size = 1) const {
    if (size != 0 && n > (end_ - offset_) / size)
      fail(name, "at most " + std::to_string((end_ - offset_) / size) + " values (the bytes left)",
           std::to_string(n));
  }
  [[noreturn]] void fail(std::string_view name, const std::string& expected,
                         const std::string& found) const {
    throw InputError(path_ + ": at byte " + std::to_string(record_offset_) + ", record '" +
                     full_name(name) + "': expected " + expected + ", found " + found);
  }

  /// @brief Read the next record's header (also for a generic walk: the fuzz target).
  RecordHeader next_header() {
    record_offset_ = offset_;
    RecordHeader h;
    std::uint16_t len = 0;
    get(&len, 2, "");
    h.name.resize(len);
    if (len > end_ - offset_) truncated("");
    get(h.name.data(), len, "");
    std::uint8_t type = 0;
    get(&type, 1, h.name);
    if (type > static_cast<std::uint8_t>(Type::kBool))
      throw InputError(path_ + ": at byte " + std::to_string(record_offset_) + ", record '" +
                       h.name + "': unknown value type " + std::to_string(type));
    h.type = static_cast<Type>(type);
    get(&h.size, 4, h.name);
    get(&h.count, 8, h.name);
    return h;
  }
  /// @brief Skip the values of the record just read (generic walk).
  void skip_values(const RecordHeader& h) {
    if (h.size != 0 && h.count > (end_ - offset_) / h.size) truncated(h.name);
    const std::uint64_t n = h.count * h.size;
    if (std::fseek(file_, static_cast<long>(n), SEEK_CUR) != 0) truncated(h.name);
    offset_ += n;
  }
  bool at_end() const { return offset_ == end_; }

 private:
  void expect(std::string_view name, Type t, std::uint32_t size) {
    rec_ = next_header();
    const std::string want = full_name(name);
    if (rec_.name != want)
      fail(name, "this record", "'" + rec_.name + "' (written by another fracopt version?)");
    if (rec_.type != t || rec_.size != size)
      fail(name, type_name(t, size), type_name(rec_.type, rec_.size));
  }
  void get(void* data, std::size_t n, std::string_view name) {
    if (n > end_ - offset_ || std::fread(data, 1, n, file_) != n) truncated(name);
    offset_ += n;
  }
  [[noreturn]] void truncated(std::string_view name) const {
    throw InputError(path_ + ": at byte " + std::to_string(offset_) +
                     (name.empty() ? std::string() : ", record '" + std::string(name) + "'") +
                     ": the checkpoint ends early; expected more bytes (truncated?)");
  }
  std::FILE* file_;
  std::string path_;
  std::uint64_t offset_, end_;
  std::uint64_t record_offset_ = 0;
  RecordHeader rec_;
};

}  // namespace fracopt::state
