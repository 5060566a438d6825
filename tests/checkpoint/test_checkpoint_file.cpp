// The checkpoint file and its store: CRC-32 against its published check value; every
// header byte and a payload byte corrupted is refused with a message naming the file,
// and the store falls back to the previous checkpoint; another case hash or format
// version is refused; the last two are kept; the whole chain (model -> file -> fresh
// model) restarts bit for bit.
#include "cases/checkpoint/checkpoint_file.hpp"
#include "cases/checkpoint/solver_snapshot.hpp"
#include "kernels/byte_stream.hpp"
#include "kernels/checksum.hpp"
#include "tests/checkpoint/restart_model.hpp"
#include "tests/checkpoint/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace rw {
namespace {

constexpr std::uint64_t kHash = 0x0123456789abcdefull;

std::vector<std::byte> bytesOf(const std::string& s) {
  std::vector<std::byte> b(s.size());
  if (!s.empty()) std::memcpy(b.data(), s.data(), s.size());
  return b;
}

std::vector<std::byte> readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytesOf(std::string(raw.begin(), raw.end()));
}

void writeFile(const std::filesystem::path& p, const std::vector<std::byte>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// The CRC-32 catalogue's check value (Williams' "Painless guide"; zlib's crc32).
TEST(Crc32, PublishedCheckValueAndIncremental) {
  EXPECT_EQ(crc32(bytesOf("123456789")), 0xCBF43926u);
  EXPECT_EQ(crc32(bytesOf("")), 0u);
  EXPECT_EQ(crc32(bytesOf("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
  const std::vector<std::byte> all = bytesOf("a longer text, to cross the 8-byte rounds: 0123456789abcdef");
  for (std::size_t cut : {0, 1, 7, 8, 9, 30}) {
    const std::span<const std::byte> s(all);
    EXPECT_EQ(crc32(s.subspan(cut), crc32(s.first(cut))), crc32(s)) << cut;
  }
}

TEST(CheckpointFile, RoundTrip) {
  CheckpointHeader h;
  h.case_hash = kHash, h.step = 1234, h.time = 0.0123;
  const auto solver = bytesOf("solver state"), user = bytesOf("probes");
  const Checkpoint c = decodeCheckpoint(encodeCheckpoint(h, solver, user), kHash, "x");
  EXPECT_EQ(c.header.step, 1234);
  EXPECT_EQ(c.header.time, 0.0123);
  EXPECT_EQ(c.solver, solver);
  EXPECT_EQ(c.user, user);
  EXPECT_EQ(c.header.solver_size, solver.size());
}

std::string refusal(const std::vector<std::byte>& b, std::uint64_t hash = kHash) {
  try {
    decodeCheckpoint(b, hash, "FILE");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

// Every header byte (each field) and payload bytes: flipped, refused.
TEST(CheckpointFile, EveryCorruptByteIsRefused) {
  CheckpointHeader h;
  h.case_hash = kHash, h.step = 7, h.time = 1.5;
  const std::vector<std::byte> good = encodeCheckpoint(h, bytesOf("solver payload bytes"), bytesOf("user"));
  ASSERT_EQ(refusal(good), "");
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::vector<std::byte> bad = good;
    bad[i] ^= std::byte{0x10};
    const std::string why = refusal(bad);
    EXPECT_EQ(why.rfind("checkpoint FILE: ", 0), 0u) << "byte " << i << ": " << why;
    if (i >= 8 && i < 64) {
      EXPECT_NE(why.find("header checksum"), std::string::npos) << i << ": " << why;
    } else if (i >= 64) {
      EXPECT_NE(why.find("payload checksum"), std::string::npos) << i << ": " << why;
    }
  }
  EXPECT_NE(refusal(std::vector<std::byte>(good.begin(), good.end() - 1)).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(std::vector<std::byte>(good.begin(), good.begin() + 20)).find("truncated"), std::string::npos);
}

TEST(CheckpointFile, OtherCaseAndOtherVersionAreRefused) {
  CheckpointHeader h;
  h.case_hash = kHash;
  const auto b = encodeCheckpoint(h, bytesOf("s"), {});
  EXPECT_NE(refusal(b, kHash + 1).find("case hash 0123456789abcdef"), std::string::npos) << refusal(b, kHash + 1);
  h.version = kCheckpointFormatVersion + 1;
  const std::string why = refusal(encodeCheckpoint(h, bytesOf("s"), {}));
  EXPECT_NE(why.find("format version " + std::to_string(kCheckpointFormatVersion + 1)), std::string::npos) << why;
}

TEST(CheckpointStore, KeepsTheLastTwoAndRemovesLeftovers) {
  test::TempDir tmp;
  CheckpointStore store(tmp.path, kHash);
  writeFile(tmp.path / ".checkpoint-000000000001.rwck.tmp999", bytesOf("half"));  // an interrupted write
  for (int s : {10, 20, 30}) store.write(s, 0.1 * s, bytesOf("state " + std::to_string(s)), {});
  auto files = store.files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "checkpoint-000000000030.rwck");
  EXPECT_EQ(files[1].filename(), "checkpoint-000000000020.rwck");
  EXPECT_FALSE(std::filesystem::exists(tmp.path / ".checkpoint-000000000001.rwck.tmp999"));
  store.write(25, 2.5, bytesOf("after a resume from 20"), {});  // 30 is not this run's future
  files = store.files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "checkpoint-000000000025.rwck");
}

// A corrupt newest checkpoint (header field or payload) is refused with one line naming
// the file and why; the previous one is used.
TEST(CheckpointStore, FallsBackToThePreviousValidOne) {
  for (std::size_t at : {std::size_t{8}, std::size_t{16}, std::size_t{24}, std::size_t{32}, std::size_t{40},
                         std::size_t{48}, std::size_t{56}, std::size_t{60}, std::size_t{70}}) {
    test::TempDir tmp;
    CheckpointStore store(tmp.path, kHash);
    store.write(100, 1.0, bytesOf("older state"), bytesOf("u1"));
    const auto newest = store.write(200, 2.0, bytesOf("newer state"), bytesOf("u2"));
    std::vector<std::byte> b = readFile(newest);
    b[at] ^= std::byte{1};
    writeFile(newest, b);
    std::vector<std::string> refusals;
    const auto c = store.readNewest(refusals);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->header.step, 100);
    EXPECT_EQ(c->user, bytesOf("u1"));
    ASSERT_EQ(refusals.size(), 1u);
    EXPECT_EQ(refusals[0].rfind("checkpoint " + newest.string() + " refused: ", 0), 0u) << refusals[0];
    EXPECT_EQ(refusals[0].find('\n'), std::string::npos);
  }
}

TEST(CheckpointStore, NothingValidGivesNullopt) {
  test::TempDir tmp;
  CheckpointStore other(tmp.path, kHash + 1);
  other.write(5, 0.5, bytesOf("another case"), {});
  CheckpointStore store(tmp.path, kHash);
  std::vector<std::string> refusals;
  EXPECT_FALSE(store.readNewest(refusals).has_value());
  ASSERT_EQ(refusals.size(), 1u);
  EXPECT_NE(refusals[0].find("another case"), std::string::npos) << refusals[0];
}

// Model -> checkpoint file -> fresh model, through the store: continues bit for bit.
// A checkpoint whose solver bytes do not fit the model is refused by restoreSolver
// (the model left as it was) and the previous one is used.
TEST(CheckpointStore, RestartThroughTheFileIsBitwise) {
  test::TempDir tmp;
  CheckpointStore store(tmp.path, kHash);
  test::RestartModel ref;
  const std::vector<const ContactInterface*> cref{ref.contact.get()};
  while (ref.d.cycle() < 30) ASSERT_TRUE(ref.d.step().ok());
  store.write(ref.d.cycle(), ref.d.time(), captureSolver(ref.d, cref), bytesOf("driver"));
  while (ref.d.cycle() < 45) ASSERT_TRUE(ref.d.step().ok());
  // A newer checkpoint with a valid file but solver bytes of another model.
  std::vector<std::byte> wrong = captureSolver(ref.d, cref);
  wrong.resize(wrong.size() - 8);
  store.write(ref.d.cycle(), ref.d.time(), wrong, {});
  while (ref.d.cycle() < 80) ASSERT_TRUE(ref.d.step().ok());

  test::RestartModel fresh;
  const std::vector<const ContactInterface*> cfresh_c{fresh.contact.get()};
  const std::vector<std::byte> before = captureSolver(fresh.d, cfresh_c);
  std::vector<ContactInterface*> cfresh{fresh.contact.get()};
  std::vector<std::string> refusals;
  const auto c = store.readNewest(refusals, [&](const Checkpoint& ck) {
    if (ck.header.step == 45) {
      EXPECT_THROW(restoreSolver(fresh.d, cfresh, ck.solver), StateFormatError);
      EXPECT_EQ(captureSolver(fresh.d, cfresh_c), before) << "a refused snapshot changed the model";
    }
    restoreSolver(fresh.d, cfresh, ck.solver);
  });
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->header.step, 30);
  EXPECT_EQ(c->user, bytesOf("driver"));
  ASSERT_EQ(refusals.size(), 1u);
  EXPECT_NE(refusals[0].find("snapshot"), std::string::npos) << refusals[0];
  while (fresh.d.cycle() < 80) ASSERT_TRUE(fresh.d.step().ok());
  EXPECT_EQ(captureSolver(fresh.d, cfresh_c), captureSolver(ref.d, cref));
}

}  // namespace
}  // namespace rw
