#include "encoder/npy.h"

#include "common/temp_file.h"

#include "common/input_file.h"
#include "common/parse_number.h"

#include <cstring>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <vector>

namespace mb {
namespace {

// A header of exactly 128 bytes, so that the row count can be rewritten in place at the end.
std::string npy_header(std::int64_t rows, std::int64_t dim) {
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                     std::to_string(dim) + "), }";
  std::size_t total = 10 + dict.size() + 1;
  const std::size_t padded = 128;
  dict.append(padded - total, ' ');
  dict += '\n';
  std::string h = "\x93NUMPY";
  h += '\x01';
  h += '\x00';
  const auto len = static_cast<std::uint16_t>(dict.size());
  h += static_cast<char>(len & 0xff);
  h += static_cast<char>(len >> 8);
  return h + dict;
}

}  // namespace

NpyWriter::NpyWriter(const std::string& path, std::int64_t dim)
    : path_(path), tmp_(createTempFile(path)), out_(tmp_, std::ios::binary | std::ios::trunc), dim_(dim) {
  if (!out_) throw std::runtime_error("cannot create " + tmp_);
  const std::string h = npy_header(0, dim);
  out_.write(h.data(), static_cast<std::streamsize>(h.size()));
}

void NpyWriter::append(const Features& f) {
  if (f.dim != dim_) throw std::runtime_error(path_ + ": appending rows of " + std::to_string(f.dim) + " values to an array of " + std::to_string(dim_));
  out_.write(reinterpret_cast<const char*>(f.values.data()), static_cast<std::streamsize>(f.rows * f.dim * sizeof(float)));
  rows_ += f.rows;
  if (!out_) throw std::runtime_error("write error on " + path_);
}

NpyWriter::~NpyWriter() {
  if (closed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void NpyWriter::close() {
  const std::string h = npy_header(rows_, dim_);
  out_.seekp(0);
  out_.write(h.data(), static_cast<std::streamsize>(h.size()));
  out_.close();
  if (!out_) throw std::runtime_error("write error on " + tmp_);
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp_ + " to " + path_ + ": " + ec.message());
  closed_ = true;
}

void writeNpy(const std::string& path, const Features& f) {
  NpyWriter w(path, f.dim);
  w.append(f);
  w.close();
}

Features readNpy(const std::string& path) {
  const std::uintmax_t file_size = requireRegularFile(path, "npy file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("npy file " + path + ": cannot open");
  char pre[10];
  if (!in.read(pre, 10) || std::memcmp(pre, "\x93NUMPY", 6) != 0) throw std::runtime_error("npy file " + path + ": not a .npy file");
  if (pre[6] != 1) throw std::runtime_error("npy file " + path + ": unsupported format version " + std::to_string(int(pre[6])));
  const std::size_t len = static_cast<unsigned char>(pre[8]) | (static_cast<unsigned char>(pre[9]) << 8);
  std::string header(len, '\0');
  if (!in.read(header.data(), static_cast<std::streamsize>(len))) throw std::runtime_error("npy file " + path + ": truncated header");
  std::smatch m;
  if (header.find("'descr': '<f4'") == std::string::npos) throw std::runtime_error("npy file " + path + ": dtype is not '<f4' (float32)");
  if (header.find("'fortran_order': False") == std::string::npos) throw std::runtime_error("npy file " + path + ": not C order");
  if (!std::regex_search(header, m, std::regex(R"('shape': \((\d+), (\d+)\))"))) {
    throw std::runtime_error("npy file " + path + ": not a 2-D array (header " + header + ")");
  }
  Features f;
  const std::string where = "npy file " + path;
  f.rows = parseInteger(m[1].str(), 0, std::int64_t(1) << 40, "shape[0]", where);
  f.dim = parseInteger(m[2].str(), 0, std::int64_t(1) << 20, "shape[1]", where);
  // The shape is checked against the file's size before the rows are allocated.
  const std::uintmax_t data = file_size - 10 - len;
  if (static_cast<std::uintmax_t>(f.rows) * static_cast<std::uintmax_t>(f.dim) * sizeof(float) > data)
    throw std::runtime_error(where + ": shape (" + m[1].str() + ", " + m[2].str() + ") needs more than the " +
                             std::to_string(data) + " data bytes in the file");
  f.values.resize(static_cast<std::size_t>(f.rows * f.dim));
  if (!in.read(reinterpret_cast<char*>(f.values.data()), static_cast<std::streamsize>(f.values.size() * sizeof(float)))) {
    throw std::runtime_error("npy file " + path + ": truncated data (expected " + std::to_string(f.rows) + " x " + std::to_string(f.dim) + " float32)");
  }
  return f;
}

}  // namespace mb
