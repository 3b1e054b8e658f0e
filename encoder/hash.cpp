#include "encoder/hash.h"

#include <cstdio>
#include <algorithm>
#include <cstring>

namespace mb {
namespace {
inline std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
inline std::uint64_t fmix(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ull;
  k ^= k >> 33;
  return k;
}
}  // namespace

void Hasher::mix(std::uint64_t w) {
  a_ = rotl(a_ ^ (w * 0x87c37b91114253d5ull), 31) * 0x4cf5ad432745937full;
  b_ = rotl(b_ + w, 27) * 0x9e3779b97f4a7c15ull + a_;
}

void Hasher::update(const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  total_ += n;
  if (fill_) {
    const std::size_t take = std::min<std::size_t>(8 - fill_, n);
    std::memcpy(buf_ + fill_, p, take);
    fill_ += static_cast<unsigned>(take);
    p += take;
    n -= take;
    if (fill_ < 8) return;
    std::uint64_t w;
    std::memcpy(&w, buf_, 8);
    mix(w);
    fill_ = 0;
  }
  for (; n >= 8; n -= 8, p += 8) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    mix(w);
  }
  std::memcpy(buf_, p, n);
  fill_ = static_cast<unsigned>(n);
}

void Hasher::update(const std::string& s) {
  updateU64(s.size());
  update(s.data(), s.size());
}

std::string Hasher::hex() const {
  Hasher h = *this;
  std::uint64_t tail = 0;
  std::memcpy(&tail, h.buf_, h.fill_);
  h.mix(tail ^ (std::uint64_t(h.fill_) << 56));
  h.mix(h.total_);
  const std::uint64_t x = fmix(h.a_ + h.b_), y = fmix(h.b_ ^ rotl(h.a_, 17));
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(x), static_cast<unsigned long long>(y));
  return out;
}

}  // namespace mb
