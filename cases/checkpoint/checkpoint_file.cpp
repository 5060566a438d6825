#include "cases/checkpoint/checkpoint_file.hpp"

#include "kernels/checksum.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

namespace rw {

namespace {

static_assert(std::endian::native == std::endian::little, "checkpoint files are little-endian");

constexpr char kMagic[8] = {'R', 'W', 'C', 'H', 'K', 'P', 'T', '\n'};
constexpr const char* kPrefix = "checkpoint-";
constexpr const char* kSuffix = ".rwck";

template <class T>
void put(std::vector<std::byte>& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}
template <class T>
T get(std::span<const std::byte> b, std::size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

std::string hex16(std::uint64_t v) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

// Step of a checkpoint file name, -1 when it is not one.
std::int64_t stepOfName(const std::string& name) {
  const std::size_t np = std::strlen(kPrefix), ns = std::strlen(kSuffix);
  if (name.size() != np + 12 + ns || name.compare(0, np, kPrefix) != 0 || name.compare(np + 12, ns, kSuffix) != 0)
    return -1;
  std::int64_t s = 0;
  for (std::size_t i = np; i < np + 12; ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
    s = 10 * s + (name[i] - '0');
  }
  return s;
}

std::string errnoText(const std::string& what, const std::filesystem::path& p) {
  return what + " " + p.string() + ": " + std::strerror(errno);
}

}  // namespace

std::uint64_t caseHashValue(const std::string& hex) {
  if (hex.size() != 16 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    throw std::invalid_argument("case hash '" + hex + "': expected 16 hex digits");
  return std::stoull(hex, nullptr, 16);
}

std::vector<std::byte> encodeCheckpoint(CheckpointHeader h, std::span<const std::byte> solver,
                                        std::span<const std::byte> user) {
  h.solver_size = solver.size(), h.user_size = user.size();
  std::vector<std::byte> b(kCheckpointHeaderSize);
  b.reserve(kCheckpointHeaderSize + solver.size() + user.size());
  std::memcpy(b.data(), kMagic, 8);
  put(b, 8, h.version);
  put(b, 12, static_cast<std::uint32_t>(kCheckpointHeaderSize));
  put(b, 16, h.case_hash);
  put(b, 24, h.step);
  put(b, 32, h.time);
  put(b, 40, h.solver_size);
  put(b, 48, h.user_size);
  put(b, 56, crc32(user, crc32(solver)));
  put(b, 60, crc32(std::span<const std::byte>(b.data(), 60)));
  b.insert(b.end(), solver.begin(), solver.end());
  b.insert(b.end(), user.begin(), user.end());
  return b;
}

Checkpoint decodeCheckpoint(std::span<const std::byte> b, std::uint64_t expected_case_hash, const std::string& name) {
  const auto refuse = [&](const std::string& why) { return CheckpointError("checkpoint " + name + ": " + why); };
  if (b.size() < kCheckpointHeaderSize)
    throw refuse("only " + std::to_string(b.size()) + " bytes, shorter than the " +
                 std::to_string(kCheckpointHeaderSize) + "-byte header (truncated)");
  if (std::memcmp(b.data(), kMagic, 8) != 0) throw refuse("not a railweld checkpoint (no RWCHKPT magic)");
  if (get<std::uint32_t>(b, 60) != crc32(b.first(60))) throw refuse("header checksum mismatch (corrupt header)");
  Checkpoint c;
  CheckpointHeader& h = c.header;
  h.version = get<std::uint32_t>(b, 8);
  if (h.version != kCheckpointFormatVersion)
    throw refuse("format version " + std::to_string(h.version) + ", this railweld reads version " +
                 std::to_string(kCheckpointFormatVersion));
  if (get<std::uint32_t>(b, 12) != kCheckpointHeaderSize)
    throw refuse("header size " + std::to_string(get<std::uint32_t>(b, 12)) + ", expected " +
                 std::to_string(kCheckpointHeaderSize));
  h.case_hash = get<std::uint64_t>(b, 16);
  if (h.case_hash != expected_case_hash)
    throw refuse("written for case hash " + hex16(h.case_hash) + ", this case is " + hex16(expected_case_hash) +
                 " (another case or other settings)");
  h.step = get<std::int64_t>(b, 24);
  h.time = get<double>(b, 32);
  h.solver_size = get<std::uint64_t>(b, 40);
  h.user_size = get<std::uint64_t>(b, 48);
  const std::uint64_t body = b.size() - kCheckpointHeaderSize;
  if (h.solver_size > body || h.user_size != body - h.solver_size)
    throw refuse("payload sizes " + std::to_string(h.solver_size) + " + " + std::to_string(h.user_size) +
                 " bytes, the file holds " + std::to_string(body) + " after the header (truncated or corrupt)");
  const auto solver = b.subspan(kCheckpointHeaderSize, h.solver_size);
  const auto user = b.subspan(kCheckpointHeaderSize + h.solver_size);
  if (get<std::uint32_t>(b, 56) != crc32(user, crc32(solver))) throw refuse("payload checksum mismatch (corrupt data)");
  if (h.step < 0) throw refuse("negative step " + std::to_string(h.step));
  c.file = name;
  c.solver.assign(solver.begin(), solver.end());
  c.user.assign(user.begin(), user.end());
  return c;
}

void writeFileAtomically(const std::filesystem::path& file, std::span<const std::byte> bytes) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  std::string tmp_name = ".";  // appended piecewise: "." + string trips GCC 12's -Wrestrict
  tmp_name += file.filename().string();
  tmp_name += ".tmp";
  tmp_name += std::to_string(::getpid());
  const std::filesystem::path tmp = dir / tmp_name;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw std::runtime_error(errnoText("cannot create", tmp));
  const auto fail = [&](const std::string& what) {
    const std::string msg = errnoText(what, tmp);
    ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error(msg);
  };
  const auto* p = reinterpret_cast<const char*>(bytes.data());
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;  // a signal (the interruption handler) arrived
    if (n <= 0) fail("cannot write");
    p += n, left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("cannot fsync");
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(errnoText("cannot close", tmp));
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    const std::string msg = errnoText("cannot rename into", file);
    ::unlink(tmp.c_str());
    throw std::runtime_error(msg);
  }
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {  // the rename is durable once the folder is synced
    ::fsync(dfd);
    ::close(dfd);
  }
}

CheckpointStore::CheckpointStore(std::filesystem::path dir, std::uint64_t case_hash, int keep)
    : dir_(std::move(dir)), case_hash_(case_hash), keep_(keep) {
  if (keep_ < 1) throw std::invalid_argument("checkpoint store: keep " + std::to_string(keep_) + ", expected >= 1");
  std::filesystem::create_directories(dir_);
}

std::vector<std::filesystem::path> CheckpointStore::files() const {
  std::vector<std::pair<std::int64_t, std::filesystem::path>> found;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    const std::int64_t s = stepOfName(e.path().filename().string());
    if (s >= 0 && e.is_regular_file()) found.emplace_back(s, e.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::filesystem::path> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

std::filesystem::path CheckpointStore::write(std::int64_t step, double time, std::span<const std::byte> solver,
                                             std::span<const std::byte> user) {
  if (step < 0 || step > 999'999'999'999)
    throw std::invalid_argument("checkpoint: step " + std::to_string(step) + " outside [0, 10^12)");
  char name[64];
  std::snprintf(name, sizeof name, "%s%012lld%s", kPrefix, static_cast<long long>(step), kSuffix);
  const std::filesystem::path file = dir_ / name;
  CheckpointHeader h;
  h.case_hash = case_hash_, h.step = step, h.time = time;
  writeFileAtomically(file, encodeCheckpoint(h, solver, user));
  int kept = 0;
  for (const auto& f : files()) {
    const std::int64_t s = stepOfName(f.filename().string());
    if (s > step || (s <= step && ++kept > keep_)) std::filesystem::remove(f);
  }
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(std::string(".") + kPrefix, 0) == 0 && n.find(std::string(kSuffix) + ".tmp") != std::string::npos)
      std::filesystem::remove(e.path());
  }
  return file;
}

std::optional<Checkpoint> CheckpointStore::readNewest(std::vector<std::string>& refusals,
                                                      const std::function<void(const Checkpoint&)>& apply) const {
  for (const auto& f : files()) {
    try {
      std::ifstream in(f, std::ios::binary | std::ios::ate);
      if (!in) throw CheckpointError("checkpoint " + f.string() + ": cannot open (" + std::strerror(errno) + ")");
      std::vector<std::byte> raw(static_cast<std::size_t>(in.tellg()));
      in.seekg(0);
      if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size())))
        throw CheckpointError("checkpoint " + f.string() + ": cannot read");
      Checkpoint c = decodeCheckpoint(raw, case_hash_, f.string());
      if (c.header.step != stepOfName(f.filename().string()))
        throw CheckpointError("checkpoint " + f.string() + ": holds step " + std::to_string(c.header.step) +
                              ", its name another (renamed file)");
      if (apply) apply(c);
      return c;
    } catch (const std::exception& e) {
      std::string why = e.what();
      const std::string own = "checkpoint " + f.string() + ": ";
      if (why.rfind(own, 0) == 0) why.erase(0, own.size());
      refusals.push_back("checkpoint " + f.string() + " refused: " + why);
    }
  }
  return std::nullopt;
}

}  // namespace rw
