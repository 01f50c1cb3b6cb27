#include "fracopt/io/global_heap_check.hpp"

#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <string>
#include <string_view>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fracopt/design/errors.hpp"

namespace fracopt::io {
namespace {

constexpr std::string_view kCollection{"GCOL", 4};

// A read-only view of the whole file; unmapped on scope exit.
class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && st.st_size > 0) {
      void* p =
          ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
      if (p != MAP_FAILED) {
        data_ = static_cast<const unsigned char*>(p);
        size_ = static_cast<std::size_t>(st.st_size);
      }
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<unsigned char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  const unsigned char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
};

std::uint64_t little_endian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// HDF5's "size of lengths" from the superblock at offset 0 (fracopt writes it there); 8, HDF5's
// default, when the superblock is elsewhere.
int length_size(const MappedFile& f) {
  const unsigned char* d = f.data();
  if (f.size() < 16 || std::memcmp(d, kHdf5Signature.data(), kHdf5Signature.size()) != 0) return 8;
  const int version = d[8];
  const int size = version <= 1 ? d[14] : d[10];
  return size == 2 || size == 4 || size == 8 ? size : 8;
}

[[noreturn]] void damaged(const std::filesystem::path& path, std::size_t offset,
                          const std::string& what) {
  throw InputError(path.string() + ": damaged HDF5 global heap (variable-length strings) at byte " +
                   std::to_string(offset) + ": " + what +
                   "; expected a results file as fracopt writes it (truncated or overwritten?)");
}

bool is_collection(const MappedFile& f, std::size_t o) {
  const unsigned char* d = f.data();
  return o + 8 <= f.size() && std::memcmp(d + o, kCollection.data(), 4) == 0 && d[o + 4] == 1 &&
         d[o + 5] == 0 && d[o + 6] == 0 && d[o + 7] == 0;
}

// An object of a collection: where its bytes start in the file, and how many there are.
struct HeapObject {
  std::size_t data = 0;
  std::uint64_t size = 0;
};

// Walks the collection at `at`, refusing one whose objects do not fit; with `objects`, records
// each object by index.
void check_collection(const std::filesystem::path& path, const MappedFile& f, std::size_t at,
                      int len, std::map<std::uint64_t, HeapObject>* objects = nullptr) {
  const unsigned char* d = f.data();
  const std::size_t header = 8 + static_cast<std::size_t>(len);         // signature, version, size
  const std::size_t object_header = 8 + static_cast<std::size_t>(len);  // index, refs, size
  if (at + header > f.size())
    damaged(path, at, "the collection header runs past the end of the file");
  const std::uint64_t size = little_endian(d + at + 8, len);
  if (size < header || size > f.size() - at)
    damaged(path, at,
            "a collection of " + std::to_string(size) + " bytes in a file of " +
                std::to_string(f.size()));
  const std::size_t end = at + static_cast<std::size_t>(size);
  std::size_t p = at + header;
  // As HDF5's H5HG__cache_heap_deserialize walks it: a tail too small for an object header is
  // free space; object 0 is the free-space object and its size includes its header.
  while (p < end) {
    if (p + object_header > end) break;
    const std::uint64_t index = little_endian(d + p, 2);
    const std::uint64_t object = little_endian(d + p + 8, len);
    const std::uint64_t aligned = (object + 7) / 8 * 8;
    const std::uint64_t need = index > 0 ? object_header + aligned : object;
    if (need == 0) damaged(path, p, "a free-space object of size 0");
    if (need > end - p) {
      damaged(path, p,
              "object " + std::to_string(index) + " of " + std::to_string(object) +
                  " bytes runs past its collection's end");
    }
    if (objects && index > 0) (*objects)[index] = {p + object_header, object};
    p += static_cast<std::size_t>(need);
  }
}

}  // namespace

void check_global_heaps(const std::filesystem::path& path) {
  const MappedFile f(path);
  if (!f.data()) return;  // unreadable or empty: the HDF5 open reports it
  const int len = length_size(f);
  const unsigned char* d = f.data();
  const std::size_t n = f.size();
  // Collections start on any byte; a signature followed by version 1 and three zero bytes is
  // taken for one (the chance of that in fracopt's numeric data is negligible).
  for (std::size_t at = 0; at + 8 <= n;) {
    const void* hit = std::memchr(d + at, 'G', n - at - 7);
    if (!hit) break;
    const std::size_t o = static_cast<std::size_t>(static_cast<const unsigned char*>(hit) - d);
    if (o + 8 > n) break;
    if (is_collection(f, o)) check_collection(path, f, o, len);
    at = o + 1;
  }
}

std::vector<std::optional<std::string>> read_heap_strings(const std::filesystem::path& path,
                                                          const std::vector<HeapReference>& refs,
                                                          const std::string& where) {
  std::vector<std::optional<std::string>> out;
  out.reserve(refs.size());
  std::map<std::uint64_t, std::map<std::uint64_t, HeapObject>> collections;
  const MappedFile f(path);
  if (!f.data()) throw InputError(path.string() + ": cannot be read to check " + where);
  const int len = length_size(f);
  const std::string expected =
      "; expected a results file as fracopt writes it (truncated or overwritten?)";
  for (const auto& r : refs) {
    if (r.collection == 0) {
      // A null string is stored as zeros: a length there is damage.
      if (r.length != 0)
        throw InputError(path.string() + ": " + where + ": a null variable-length string of " +
                         std::to_string(r.length) + " bytes" + expected);
      out.emplace_back(std::nullopt);
      continue;
    }
    const auto bad = [&](const std::string& what) {
      throw InputError(path.string() + ": " + where + ": a variable-length string refers to " +
                       "object " + std::to_string(r.index) + " of the global heap collection at " +
                       "byte " + std::to_string(r.collection) + ", " + what + expected);
    };
    auto it = collections.find(r.collection);
    if (it == collections.end()) {
      if (r.collection > f.size() || !is_collection(f, static_cast<std::size_t>(r.collection)))
        bad("but there is no collection there");
      std::map<std::uint64_t, HeapObject> objects;
      check_collection(path, f, static_cast<std::size_t>(r.collection), len, &objects);
      it = collections.emplace(r.collection, std::move(objects)).first;
    }
    const auto obj = it->second.find(r.index);
    if (obj == it->second.end()) bad("which it does not hold");
    if (obj->second.size != r.length)
      bad("of " + std::to_string(obj->second.size) + " bytes, for a string of " +
          std::to_string(r.length));
    out.emplace_back(std::string(reinterpret_cast<const char*>(f.data() + obj->second.data),
                                 static_cast<std::size_t>(r.length)));
  }
  return out;
}

}  // namespace fracopt::io
