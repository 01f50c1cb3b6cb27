#include "fracopt/io/checkpoint_file.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <unistd.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/atomic_file.hpp"

namespace fracopt::io {

namespace {

constexpr std::array<char, 16> kMagic = {'F', 'R', 'A', 'C', 'O',  'P',  'T',    ' ',
                                         'C', 'K', 'P', 'T', '\r', '\n', '\x1a', '\n'};
constexpr std::uint64_t kHeaderBytes = 16 + 4 + 4 + 8;
constexpr std::uint64_t kTrailerBytes = 8;

template <class Ar>
void identity_fields(Ar& ar, CheckpointIdentity& id) {
  ar("identity.design_name", id.design_name);
  ar("identity.design_hash", id.design_hash);
  ar("identity.fidelity", id.fidelity);
  ar("identity.seed", id.seed);
  ar("identity.threads", id.threads);
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

// Opens the file, checks magic, version, length and checksum; leaves it at the first record.
// Returns the payload's end offset.
std::uint64_t open_envelope(const std::filesystem::path& path, std::FILE*& file) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(name + ": is a directory; expected a fracopt checkpoint");
  file = std::fopen(path.c_str(), "rb");
  if (!file) throw InputError(name + ": cannot open the checkpoint (" + std::strerror(errno) + ")");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(name + ": cannot read the checkpoint's size");
  std::array<char, 16> magic{};
  std::uint32_t version = 0, zero = 0;
  std::uint64_t length = 0;
  if (size < kHeaderBytes || std::fread(magic.data(), 1, 16, file) != 16 ||
      std::fread(&version, 4, 1, file) != 1 || std::fread(&zero, 4, 1, file) != 1 ||
      std::fread(&length, 8, 1, file) != 1) {
    throw InputError(name + ": " + std::to_string(size) +
                     " bytes, shorter than a checkpoint's header; expected a fracopt checkpoint "
                     "(truncated?)");
  }
  if (magic != kMagic)
    throw InputError(name +
                     ": not a fracopt checkpoint (its first bytes are not \"FRACOPT CKPT\")");
  if (version != kCheckpointVersion)
    throw InputError(name + ": checkpoint format version " + std::to_string(version) +
                     "; this fracopt reads version " + std::to_string(kCheckpointVersion) +
                     " (written by another fracopt: run it from the start)");
  if (length > size || size - kHeaderBytes - kTrailerBytes != length ||
      size < kHeaderBytes + kTrailerBytes)
    throw InputError(name + ": " + std::to_string(size) + " bytes; its header says " +
                     std::to_string(length + kHeaderBytes + kTrailerBytes) +
                     "; expected a complete checkpoint (truncated?)");
  // The checksum first: a damaged record is reported as damage, not as a strange value.
  state::Checksum sum;
  std::vector<char> buf(1 << 16);
  std::uint64_t left = length;
  while (left > 0) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, buf.size()));
    if (std::fread(buf.data(), 1, want, file) != want)
      throw InputError(name + ": read failed inside the checkpoint (truncated?)");
    sum.add(buf.data(), want);
    left -= want;
  }
  std::uint64_t stored = 0;
  if (std::fread(&stored, 8, 1, file) != 1)
    throw InputError(name + ": the checkpoint ends before its checksum (truncated?)");
  if (stored != sum.value())
    throw InputError(name +
                     ": checksum mismatch; expected an undamaged checkpoint (the file "
                     "was changed or damaged after it was written)");
  if (std::fseek(file, static_cast<long>(kHeaderBytes), SEEK_SET) != 0)
    throw InputError(name + ": cannot read the checkpoint");
  return kHeaderBytes + length;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& results_path) {
  std::filesystem::path p = results_path;
  p += ".checkpoint";
  return p;
}

std::uint64_t text_hash(std::string_view text) {
  state::Checksum sum;
  sum.add(text.data(), text.size());
  return sum.value();
}

void write_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& identity,
                      double time_s, const std::function<void(state::StateWriter&)>& fields) {
  const auto tmp = partial_path(path);
  const auto fail = [&](const std::string& what) { discard_partial(tmp, what); };
  errno = 0;
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(tmp.c_str(), "wb"));
  if (!f) fail(tmp.string() + ": cannot open for writing");
  try {
    state::StateWriter w(f.get(), tmp.string());
    const std::uint32_t version = kCheckpointVersion, zero = 0;
    const std::uint64_t length = 0;  // filled in below
    w.put_unsummed(kMagic.data(), kMagic.size());
    w.put_unsummed(&version, 4);
    w.put_unsummed(&zero, 4);
    w.put_unsummed(&length, 8);
    CheckpointIdentity id = identity;
    identity_fields(w, id);
    w("time_s", time_s);
    fields(w);
    const std::uint64_t sum = w.checksum().value();
    w.put_unsummed(&sum, 8);
    const std::uint64_t bytes = w.payload_bytes();
    if (std::fseek(f.get(), 24, SEEK_SET) != 0) fail(tmp.string() + ": write failed");
    w.put_unsummed(&bytes, 8);
  } catch (const OutputError& e) {
    f.reset();
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  errno = 0;
  const bool flushed = std::fflush(f.get()) == 0 && ::fsync(::fileno(f.get())) == 0;
  const int write_errno = errno;
  if (std::fclose(f.release()) != 0 || !flushed) {
    if (!flushed) errno = write_errno;
    fail(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    errno = ec.value();
    fail(path.string() + ": cannot rename the checkpoint into place");
  }
}

CheckpointReader::CheckpointReader(const std::filesystem::path& path) : name_(path.string()) {
  try {
    const std::uint64_t end = open_envelope(path, file_);
    reader_ = std::make_unique<state::StateReader>(file_, name_, kHeaderBytes, end);
    identity_fields(*reader_, identity_);
    (*reader_)("time_s", time_s_);
  } catch (...) {
    reader_.reset();
    if (file_) std::fclose(file_);
    file_ = nullptr;
    throw;
  }
}

void CheckpointReader::check(const CheckpointIdentity& expected) const {
  const CheckpointIdentity& got = identity_;
  const auto refuse = [&](const std::string& what, const std::string& have,
                          const std::string& want) {
    throw InputError(name_ + ": a checkpoint of " + what + " " + have + "; this run has " + want +
                     "; expected a checkpoint of this run (remove it to start afresh)");
  };
  if (got.design_hash != expected.design_hash || got.design_name != expected.design_name)
    refuse("design",
           quoted(got.design_name) + " (text hash " + std::to_string(got.design_hash) + ")",
           "design " + quoted(expected.design_name) + " (text hash " +
               std::to_string(expected.design_hash) + ")");
  if (got.fidelity != expected.fidelity)
    refuse("fidelity", got.fidelity, "fidelity " + expected.fidelity);
  if (got.seed != expected.seed)
    refuse("seed", std::to_string(got.seed), "seed " + std::to_string(expected.seed));
  // The thread count is not compared: the result does not depend on it (docs/dem.md, "Force
  // blocks"), so a run resumes on a machine with another number of cores to the same bits.
}

CheckpointReader::~CheckpointReader() {
  reader_.reset();
  if (file_) std::fclose(file_);
}

void scan_checkpoint(const std::filesystem::path& path) {
  std::FILE* raw = nullptr;
  try {
    const std::uint64_t end = open_envelope(path, raw);
    state::StateReader r(raw, path.string(), kHeaderBytes, end);
    CheckpointIdentity id;
    identity_fields(r, id);
    double t = 0;
    r("time_s", t);
    while (!r.at_end()) r.skip_values(r.next_header());
  } catch (...) {
    if (raw) std::fclose(raw);
    throw;
  }
  std::fclose(raw);
}

}  // namespace fracopt::io
