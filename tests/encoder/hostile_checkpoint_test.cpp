// Checkpoints built byte by byte to attack the reader (issue 17): a pickle nesting 300000 tuples
// (it overflowed the stack, exit 139), a chain deeper than the nesting count sees, tensor sizes
// whose byte count overflows, and a folder or device named as the checkpoint.

#include "encoder/checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace mb {
namespace {

namespace fs = std::filesystem;

void put16(std::string& s, std::uint32_t v) { s.append({char(v & 0xff), char((v >> 8) & 0xff)}); }
void put32(std::string& s, std::uint32_t v) {
  put16(s, v & 0xffff);
  put16(s, v >> 16);
}

// Pickle opcodes with their arguments.
std::string unicode(const std::string& text) {  // BINUNICODE
  std::string s = "X";
  put32(s, text.size());
  return s + text;
}
std::string withIndex(char op, std::uint32_t k) {  // LONG_BINPUT 'r', LONG_BINGET 'j'
  std::string s(1, op);
  put32(s, k);
  return s;
}

// A zip archive of stored records, as torch.save writes it (local headers, directory, end record).
std::string storedZip(const std::vector<std::pair<std::string, std::string>>& records) {
  std::string out, dir;
  for (const auto& [name, data] : records) {
    const auto crc = static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(data.data()), data.size()));
    const auto offset = static_cast<std::uint32_t>(out.size());
    out += "PK\x03\x04";
    put16(out, 20), put16(out, 0), put16(out, 0), put16(out, 0), put16(out, 0);
    put32(out, crc), put32(out, data.size()), put32(out, data.size());
    put16(out, name.size()), put16(out, 0);
    out += name + data;
    dir += "PK\x01\x02";
    put16(dir, 20), put16(dir, 20), put16(dir, 0), put16(dir, 0), put16(dir, 0), put16(dir, 0);
    put32(dir, crc), put32(dir, data.size()), put32(dir, data.size());
    put16(dir, name.size()), put16(dir, 0), put16(dir, 0), put16(dir, 0), put16(dir, 0);
    put32(dir, 0), put32(dir, offset);
    dir += name;
  }
  const auto dir_offset = static_cast<std::uint32_t>(out.size());
  out += dir + "PK\x05\x06";
  put16(out, 0), put16(out, 0), put16(out, records.size()), put16(out, records.size());
  put32(out, dir.size()), put32(out, dir_offset), put16(out, 0);
  return out;
}

class HostileCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mb_hostile_ckpt_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The message importCheckpoint throws for a file holding `pickle` as archive/data.pkl.
  std::string errorOf(const std::string& pickle, const std::vector<std::pair<std::string, std::string>>& more = {}) {
    const std::string path = (dir_ / "c.pth").string();
    auto records = more;
    records.insert(records.begin(), {"archive/data.pkl", pickle});
    std::ofstream(path, std::ios::binary) << storedZip(records);
    return errorOfPath(path);
  }
  static std::string errorOfPath(const std::string& path) {
    try {
      importCheckpoint(path, CheckpointFormat::imagenet);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(HostileCheckpoint, DeeplyNestedTuplesAreRefusedNamingTheFile) {
  // None, then TUPLE1 300000 times: (((None,),),...).
  const std::string e = errorOf("\x80\x02N" + std::string(300000, '\x85') + ".");
  EXPECT_NE(e.find((dir_ / "c.pth").string()), std::string::npos) << e;
  EXPECT_NE(e.find("nest more than 1000 deep"), std::string::npos) << e;
}

TEST_F(HostileCheckpoint, NestingUpToTheLimitReads) {
  // 999 tuples around None: read (then refused as no dict of tensors), not refused for depth.
  const std::string e = errorOf("\x80\x02N" + std::string(999, '\x85') + ".");
  EXPECT_EQ(e.find("nest more than"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a dict of tensors"), std::string::npos) << e;
}

TEST_F(HostileCheckpoint, ChainBuiltThroughTheMemoIsReleasedWithoutRecursion) {
  // L0 = []; then 300000 times: Lk = [], append Lk to L(k-1) (fetched from the memo), memoize Lk.
  // Each append sees a child of depth 1, so the count stays low while the chain is 300000 deep;
  // releasing it must not recurse.
  std::string p = "\x80\x02]" + withIndex('r', 0) + "0";
  for (std::uint32_t k = 1; k <= 300000; ++k)  // push L(k-1), push Lk and memoize it, append it, pop L(k-1)
    p += withIndex('j', k - 1) + "]" + withIndex('r', k) + "a0";
  p += withIndex('j', 0) + ".";
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("expected a dict of tensors"), std::string::npos) << e;
}

TEST_F(HostileCheckpoint, TensorSizesThatOverflowAreRefused) {
  // A storage of 2^62 + 1 float elements: numel * 4 overflows to 4, which the 4-byte record held.
  // {'weight': _rebuild_tensor_v2(persistent ('storage', FloatStorage, '0', 'cpu', numel), 0, (1,), (1,), False, {})}
  std::string p = "\x80\x02}(" + unicode("weight") + "ctorch._utils\n_rebuild_tensor_v2\n((" + unicode("storage") +
                  "ctorch\nFloatStorage\n" + unicode("0") + unicode("cpu") + "\x8a\x08";
  p += std::string("\x01\x00\x00\x00\x00\x00\x00\x40", 8);  // LONG1 of 8 bytes: 2^62 + 1
  p += "tQK";
  p += std::string(1, '\0');
  p += "K\x01\x85K\x01\x85\x89}tRu.";
  const std::string e = errorOf(p, {{"archive/data/0", std::string(4, '\0')}});
  EXPECT_NE(e.find("is shorter than its"), std::string::npos) << e;
}

TEST_F(HostileCheckpoint, FolderOrDeviceIsRefusedBeforeReading) {
  std::string e = errorOfPath(dir_.string());
  EXPECT_NE(e.find("checkpoint " + dir_.string() + ": is a folder"), std::string::npos) << e;
  e = errorOfPath("/dev/zero");  // read to the end, it never ends
  EXPECT_NE(e.find("/dev/zero: is not a regular file"), std::string::npos) << e;
}

}  // namespace
}  // namespace mb
