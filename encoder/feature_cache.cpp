#include "encoder/feature_cache.h"

#include "encoder/hash.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace mb {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'M', 'B', 'F', 'E', 'A', 'T', '0', '1'};

std::string payload_hash(const Features& f) {
  Hasher h;
  h.updateU64(static_cast<std::uint64_t>(f.rows));
  h.updateU64(static_cast<std::uint64_t>(f.dim));
  h.update(f.values.data(), f.values.size() * sizeof(float));
  return h.hex();
}

// Layout: magic[8] | key[32] | rows u64 | dim u64 | payload hash[32] | rows*dim float32.
constexpr std::size_t kHeader = 8 + 32 + 8 + 8 + 32;

}  // namespace

FeatureCache::FeatureCache(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (!fs::is_directory(dir_)) throw std::runtime_error("feature cache " + dir_ + ": cannot create the folder (" + ec.message() + ")");
}

std::string FeatureCache::key(const Encoder& encoder, const ImagesView& images) {
  Hasher h;
  h.update(std::string("mb-feature-cache/1"));
  h.update(encoder.fingerprint());
  h.updateU64(static_cast<std::uint64_t>(images.count));
  h.updateU64(static_cast<std::uint64_t>(images.height));
  h.updateU64(static_cast<std::uint64_t>(images.width));
  h.update(images.data, static_cast<std::size_t>(images.count * images.imageBytes()));
  return h.hex();
}

std::string FeatureCache::path(const std::string& key) const { return (fs::path(dir_) / (key + ".feat")).string(); }

std::optional<Features> FeatureCache::load(const std::string& key) const {
  last_load_damaged_ = false;
  const std::string p = path(key);
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  last_load_damaged_ = true;
  char header[kHeader];
  if (!in.read(header, kHeader) || std::memcmp(header, kMagic, 8) != 0 || std::string(header + 8, 32) != key) return std::nullopt;
  std::uint64_t rows, dim;
  std::memcpy(&rows, header + 40, 8);
  std::memcpy(&dim, header + 48, 8);
  const std::string stored_hash(header + 56, 32);
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec || dim > (1u << 20) || rows > (1ull << 36) || size != kHeader + rows * dim * sizeof(float)) return std::nullopt;
  Features f;
  f.rows = static_cast<std::int64_t>(rows);
  f.dim = static_cast<std::int64_t>(dim);
  f.values.resize(rows * dim);
  if (!in.read(reinterpret_cast<char*>(f.values.data()), static_cast<std::streamsize>(f.values.size() * sizeof(float)))) return std::nullopt;
  if (payload_hash(f) != stored_hash) return std::nullopt;
  last_load_damaged_ = false;
  return f;
}

void FeatureCache::store(const std::string& key, const Features& f) const {
  if (key.size() != 32) throw std::invalid_argument("feature cache: bad key '" + key + "'");
  const std::string p = path(key);
  // A temporary file of this call only (mkstemp), so that processes on any host sharing the folder
  // never write into one another's.
  std::string tmp = p + ".tmpXXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw std::runtime_error("feature cache: cannot create a temporary file beside " + p);
  const bool mode_set = ::fchmod(fd, 0644) == 0;
  ::close(fd);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out || !mode_set) {
      std::remove(tmp.c_str());
      throw std::runtime_error("feature cache: cannot create " + tmp);
    }
    const auto rows = static_cast<std::uint64_t>(f.rows), dim = static_cast<std::uint64_t>(f.dim);
    out.write(kMagic, 8);
    out.write(key.data(), 32);
    out.write(reinterpret_cast<const char*>(&rows), 8);
    out.write(reinterpret_cast<const char*>(&dim), 8);
    const std::string h = payload_hash(f);
    out.write(h.data(), 32);
    out.write(reinterpret_cast<const char*>(f.values.data()), static_cast<std::streamsize>(f.values.size() * sizeof(float)));
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("feature cache: write error on " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), p.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("feature cache: cannot rename " + tmp + " to " + p);
  }
}

Features FeatureCache::getOrCompute(Encoder& encoder, const ImagesView& images) {
  const std::string k = key(encoder, images);
  if (auto f = load(k)) {
    if (f->rows == images.count && f->dim == encoder.embeddingSize()) {
      ++hits_;
      return *std::move(f);
    }
    last_load_damaged_ = true;
  }
  ++(last_load_damaged_ ? damaged_ : misses_);
  Features f = encoder.encode(images);
  store(k, f);
  return f;
}

}  // namespace mb
