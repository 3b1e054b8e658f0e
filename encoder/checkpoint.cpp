#include "encoder/checkpoint.h"

#include "common/input_file.h"

#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <unordered_map>
#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace mb {
namespace {

using TensorMap = std::map<std::string, torch::Tensor>;

std::uint32_t le32(const std::string& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
std::uint16_t le16(const std::string& b, std::size_t at) {
  std::uint16_t v;
  std::memcpy(&v, b.data() + at, 2);
  return v;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("checkpoint " + path + ": " + what);
}

struct ZipEntry {
  std::size_t data;  // offset of the record's bytes
  std::size_t size;
};

// Reads the zip directory of a torch.save file and checks every record's bounds and CRC-32
// (torch.save stores records uncompressed), so a truncated or corrupt file is caught before use.
std::map<std::string, ZipEntry> read_zip(const std::string& b, const std::string& path) {
  const std::size_t n = b.size();
  if (n == 0) fail(path, "the file is empty");
  if (n >= 2 && static_cast<unsigned char>(b[0]) == 0x80 && static_cast<unsigned char>(b[1]) <= 5) {
    fail(path, "uses PyTorch's legacy (pre-1.6) serialization, which this reader does not support; re-save it in "
               "Python with torch.save(torch.load(old), new)");
  }
  if (n < 22 || std::memcmp(b.data(), "PK\x03\x04", 4) != 0) {
    fail(path, "not a torch.save zip archive (it does not start with a zip record)");
  }
  // End of central directory: the last "PK\5\6" within the final 64 KiB + 22 bytes.
  std::size_t eocd = std::string::npos;
  const std::size_t lo = n > 65557 ? n - 65557 : 0;
  for (std::size_t i = n - 22 + 1; i-- > lo;) {
    if (std::memcmp(b.data() + i, "PK\x05\x06", 4) == 0) {
      eocd = i;
      break;
    }
  }
  if (eocd == std::string::npos) fail(path, "truncated or corrupt: the zip end record is missing");
  const std::uint16_t entries = le16(b, eocd + 10);
  const std::uint32_t cd_size = le32(b, eocd + 12), cd_offset = le32(b, eocd + 16);
  if (entries == 0xFFFF || cd_size == 0xFFFFFFFFu || cd_offset == 0xFFFFFFFFu) {
    fail(path, "is a zip64 archive (over 4 GiB or 65535 records), which this reader does not support");
  }
  if (std::size_t(cd_offset) + cd_size > eocd) fail(path, "truncated or corrupt: the zip directory lies outside the file");
  std::map<std::string, ZipEntry> out;
  std::size_t at = cd_offset;
  for (unsigned e = 0; e < entries; ++e) {
    if (at + 46 > eocd || std::memcmp(b.data() + at, "PK\x01\x02", 4) != 0) {
      fail(path, "corrupt zip directory (entry " + std::to_string(e) + ")");
    }
    const std::uint16_t method = le16(b, at + 10);
    const std::uint32_t crc = le32(b, at + 16), csize = le32(b, at + 20), usize = le32(b, at + 24);
    const std::uint16_t name_len = le16(b, at + 28), extra_len = le16(b, at + 30), comment_len = le16(b, at + 32);
    const std::uint32_t local = le32(b, at + 42);
    if (at + 46 + name_len > eocd) fail(path, "corrupt zip directory (entry " + std::to_string(e) + ")");
    const std::string name(b.data() + at + 46, name_len);
    at += 46 + name_len + extra_len + comment_len;
    if (csize == 0xFFFFFFFFu || usize == 0xFFFFFFFFu || local == 0xFFFFFFFFu) {
      fail(path, "record '" + name + "' needs zip64, which this reader does not support");
    }
    if (method != 0 || csize != usize) fail(path, "record '" + name + "' is compressed; torch.save files are not");
    if (std::size_t(local) + 30 > n || std::memcmp(b.data() + local, "PK\x03\x04", 4) != 0) {
      fail(path, "corrupt zip record '" + name + "'");
    }
    const std::size_t data = std::size_t(local) + 30 + le16(b, local + 26) + le16(b, local + 28);
    if (data + csize > n) fail(path, "truncated: record '" + name + "' runs past the end of the file");
    const auto got = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(b.data() + data), static_cast<uInt>(csize)));
    if (got != crc) fail(path, "corrupt: CRC-32 mismatch in record '" + name + "'");
    out[name] = {data, csize};
  }
  return out;
}

// --- A pickle reader for torch.save's data.pkl: enough of the pickle machine (protocols 2-4) to
// rebuild dicts, lists, tuples, scalars and tensors; other Python objects become opaque values.

// Containers nest at most this deep (a state_dict nests 3-5 levels). A deeper pickle (300000
// nested tuples) is refused: it is no checkpoint, and walking it recursively overflowed the stack.
constexpr int kMaxNesting = 1000;

struct PyObj;
using Obj = std::shared_ptr<PyObj>;
struct PyObj {
  enum Kind { None, Bool, Int, Float, Str, Bytes, List, Tuple, Dict, Global, Object, Tensor } kind = None;
  std::int64_t i = 0;
  double f = 0;
  std::string s;                            // Str, Bytes, Global ("module.name")
  std::vector<Obj> items;                   // List, Tuple; Object: callable, args[, state]
  std::vector<std::pair<Obj, Obj>> dict;    // Dict, in insertion order
  torch::Tensor tensor;
  int depth = 1;                            // 1 + the deepest child's depth when it was added

  PyObj() = default;
  PyObj(const PyObj&) = delete;
  PyObj& operator=(const PyObj&) = delete;
  // Releases children with a work list, not by recursion: a chain built through the memo
  // (appending to lists already inside others) can nest deeper than `depth` records.
  ~PyObj() {
    std::vector<Obj> work;
    auto take = [&work](PyObj& o) {
      for (auto& c : o.items) work.push_back(std::move(c));
      for (auto& [k, v] : o.dict) {
        work.push_back(std::move(k));
        work.push_back(std::move(v));
      }
      o.items.clear();
      o.dict.clear();
    };
    take(*this);
    while (!work.empty()) {
      Obj o = std::move(work.back());
      work.pop_back();
      if (o && o.use_count() == 1) take(*o);
    }
  }
};

const char* kind_name(PyObj::Kind k) {
  static const char* names[] = {"None", "bool", "int", "float", "str", "bytes", "list", "tuple", "dict", "global", "object", "tensor"};
  return names[k];
}

Obj make(PyObj::Kind k) {
  auto o = std::make_shared<PyObj>();
  o->kind = k;
  return o;
}

class Unpickler {
 public:
  Unpickler(const std::string& file, const std::map<std::string, ZipEntry>& zip, std::string prefix, std::string path)
      : file_(file), zip_(zip), prefix_(std::move(prefix)), path_(std::move(path)) {
    const ZipEntry& e = zip_.at(prefix_ + "data.pkl");
    p_ = reinterpret_cast<const unsigned char*>(file_.data()) + e.data;
    end_ = p_ + e.size;
    begin_ = p_;
  }

  Obj load() {
    while (true) {
      const unsigned op = byte();
      switch (op) {
        case 0x80: byte(); break;                                     // PROTO
        case 0x95: take(8); break;                                    // FRAME
        case '(': marks_.push_back(stack_.size()); break;             // MARK
        case '.': if (stack_.empty()) bad("empty stack at STOP"); return stack_.back();  // STOP
        case '0': pop(); break;                                       // POP
        case '1': pop_mark(); break;                                  // POP_MARK
        case '2': push(top()); break;                                 // DUP
        case 'N': push(make(PyObj::None)); break;
        case 0x88: case 0x89: { auto o = make(PyObj::Bool); o->i = op == 0x88; push(o); break; }
        case 'J': { std::int32_t v; std::memcpy(&v, take(4), 4); push_int(v); break; }
        case 'K': push_int(byte()); break;
        case 'M': { std::uint16_t v; std::memcpy(&v, take(2), 2); push_int(v); break; }
        case 0x8a: push_long(byte()); break;                          // LONG1
        case 0x8b: push_long(u32()); break;                           // LONG4
        case 'G': push_binfloat(); break;                             // BINFLOAT
        case 'X': push_str(PyObj::Str, u32()); break;                 // BINUNICODE
        case 0x8c: push_str(PyObj::Str, byte()); break;               // SHORT_BINUNICODE
        case 0x8d: push_str(PyObj::Str, u64()); break;                // BINUNICODE8
        case 'T': push_str(PyObj::Bytes, u32()); break;               // BINSTRING
        case 'U': push_str(PyObj::Bytes, byte()); break;              // SHORT_BINSTRING
        case 'B': push_str(PyObj::Bytes, u32()); break;               // BINBYTES
        case 'C': push_str(PyObj::Bytes, byte()); break;              // SHORT_BINBYTES
        case 0x8e: push_str(PyObj::Bytes, u64()); break;              // BINBYTES8
        case ']': push(make(PyObj::List)); break;
        case ')': push(make(PyObj::Tuple)); break;
        case '}': push(make(PyObj::Dict)); break;
        case 0x8f: push(make(PyObj::List)); break;                    // EMPTY_SET (kept as a list)
        case 'l': case 't': case 0x91: {                              // LIST, TUPLE, FROZENSET
          auto o = make(op == 't' ? PyObj::Tuple : PyObj::List);
          o->items = pop_mark();
          nestAll(*o);
          push(o);
          break;
        }
        case 'd': {                                                   // DICT
          auto o = make(PyObj::Dict);
          auto items = pop_mark();
          if (items.size() % 2) bad("odd DICT");
          for (std::size_t k = 0; k < items.size(); k += 2) o->dict.emplace_back(items[k], items[k + 1]);
          nestAll(*o);
          push(o);
          break;
        }
        case 0x85: case 0x86: case 0x87: push_tuple(op - 0x84); break;  // TUPLE1..3
        case 'a': { Obj v = pop(); nest(*expect(top(), PyObj::List), v); top()->items.push_back(v); break; }
        case 'e': case 0x90: {                                        // APPENDS, ADDITEMS
          auto items = pop_mark();
          PyObj& list = *expect(top(), PyObj::List);
          for (const auto& v : items) nest(list, v);
          list.items.insert(list.items.end(), items.begin(), items.end());
          break;
        }
        case 's': { Obj v = pop(); Obj k = pop(); set_item(top(), k, v); break; }
        case 'u': {
          auto items = pop_mark();
          if (items.size() % 2) bad("odd SETITEMS");
          for (std::size_t k = 0; k < items.size(); k += 2) set_item(top(), items[k], items[k + 1]);
          break;
        }
        case 'q': memo_[byte()] = top(); break;                       // BINPUT
        case 'r': memo_[u32()] = top(); break;                        // LONG_BINPUT
        case 0x94: memo_[memo_.size()] = top(); break;                // MEMOIZE
        case 'h': push(memo(byte())); break;                          // BINGET
        case 'j': push(memo(u32())); break;                           // LONG_BINGET
        case 'c': {                                                   // GLOBAL
          std::string module = line(), name = line();
          auto o = make(PyObj::Global);
          o->s = module + "." + name;
          push(o);
          break;
        }
        case 0x93: {                                                  // STACK_GLOBAL
          Obj name = pop(), module = pop();
          auto o = make(PyObj::Global);
          o->s = expect(module, PyObj::Str)->s + "." + expect(name, PyObj::Str)->s;
          push(o);
          break;
        }
        case 'R': { Obj args = pop(); Obj fn = pop(); push(reduce(fn, args)); break; }
        case 0x81: {                                                  // NEWOBJ
          Obj args = pop(), cls = pop();
          auto o = make(PyObj::Object);
          o->items = {cls, args};
          nestAll(*o);
          push(o);
          break;
        }
        case 'b': {                                                   // BUILD: state is kept for objects only
          Obj state = pop();
          if (top()->kind == PyObj::Object) {
            nest(*top(), state);
            top()->items.push_back(state);
          }
          break;
        }
        case 'Q': push(persistent(pop())); break;                     // BINPERSID
        default: {
          char hex[8];
          std::snprintf(hex, sizeof hex, "0x%02x", op);
          bad(std::string("unsupported pickle opcode ") + hex);
        }
      }
    }
  }

 private:
  [[noreturn]] void bad(const std::string& what) const {
    fail(path_, "corrupt or unsupported pickle (" + what + " at byte " + std::to_string(p_ - begin_) + " of data.pkl)");
  }
  const unsigned char* take(std::size_t n) {
    if (static_cast<std::size_t>(end_ - p_) < n) bad("unexpected end");
    const unsigned char* r = p_;
    p_ += n;
    return r;
  }
  unsigned byte() { return *take(1); }
  std::uint32_t u32() { std::uint32_t v; std::memcpy(&v, take(4), 4); return v; }
  std::uint64_t u64() { std::uint64_t v; std::memcpy(&v, take(8), 8); return v; }
  std::string line() {
    const unsigned char* nl = static_cast<const unsigned char*>(std::memchr(p_, '\n', end_ - p_));
    if (!nl) bad("unterminated GLOBAL");
    std::string s(reinterpret_cast<const char*>(p_), nl - p_);
    p_ = nl + 1;
    return s;
  }
  void push(Obj o) { stack_.push_back(std::move(o)); }
  // Records that `child` now lies inside `parent`; refuses nesting deeper than kMaxNesting.
  void nest(PyObj& parent, const Obj& child) const {
    parent.depth = std::max(parent.depth, child->depth + 1);
    if (parent.depth > kMaxNesting)
      fail(path_, "corrupt or hostile pickle: containers nest more than " + std::to_string(kMaxNesting) +
                      " deep (at byte " + std::to_string(p_ - begin_) + " of data.pkl)");
  }
  void nestAll(PyObj& parent) const {
    for (const auto& c : parent.items) nest(parent, c);
    for (const auto& [k, v] : parent.dict) {
      nest(parent, k);
      nest(parent, v);
    }
  }
  void push_int(std::int64_t v) { auto o = make(PyObj::Int); o->i = v; push(o); }
  // LONG1 / LONG4: a little-endian two's complement integer of `len` bytes (at most 8 here).
  void push_long(std::uint32_t len) {
    if (len > 8) bad("integer too large");
    const unsigned char* d = take(len);
    std::int64_t v = 0;
    for (std::uint32_t k = 0; k < len; ++k) v |= std::int64_t(d[k]) << (8 * k);
    if (len > 0 && len < 8 && (d[len - 1] & 0x80)) v -= std::int64_t(1) << (8 * len);
    push_int(v);
  }
  // BINFLOAT: a big-endian IEEE double.
  void push_binfloat() {
    const unsigned char* d = take(8);
    std::uint64_t u = 0;
    for (int k = 0; k < 8; ++k) u = (u << 8) | d[k];
    auto o = make(PyObj::Float);
    std::memcpy(&o->f, &u, 8);
    push(o);
  }
  // TUPLE1..3: the top `k` stack entries as a tuple.
  void push_tuple(std::size_t k) {
    if (stack_.size() < k) bad("stack underflow");
    auto o = make(PyObj::Tuple);
    o->items.assign(stack_.end() - k, stack_.end());
    stack_.resize(stack_.size() - k);
    nestAll(*o);
    push(o);
  }
  void push_str(PyObj::Kind k, std::uint64_t len) {
    const unsigned char* d = take(len);
    auto o = make(k);
    o->s.assign(reinterpret_cast<const char*>(d), len);
    push(o);
  }
  Obj pop() {
    if (stack_.empty() || (!marks_.empty() && stack_.size() <= marks_.back())) bad("stack underflow");
    Obj o = stack_.back();
    stack_.pop_back();
    return o;
  }
  const Obj& top() const {
    if (stack_.empty()) bad("stack underflow");
    return stack_.back();
  }
  std::vector<Obj> pop_mark() {
    if (marks_.empty()) bad("no MARK");
    const std::size_t m = marks_.back();
    marks_.pop_back();
    std::vector<Obj> items(stack_.begin() + m, stack_.end());
    stack_.resize(m);
    return items;
  }
  Obj memo(std::size_t k) const {
    auto it = memo_.find(k);
    if (it == memo_.end()) bad("unknown memo entry");
    return it->second;
  }
  const Obj& expect(const Obj& o, PyObj::Kind k) const {
    if (o->kind != k) bad(std::string("expected a ") + kind_name(k) + ", found a " + kind_name(o->kind));
    return o;
  }
  void set_item(const Obj& d, Obj k, Obj v) {
    expect(d, PyObj::Dict);
    nest(*d, k);
    nest(*d, v);
    d->dict.emplace_back(std::move(k), std::move(v));
  }

  static std::int64_t as_int(const Obj& o) { return o->kind == PyObj::Int || o->kind == PyObj::Bool ? o->i : -1; }

  Obj reduce(const Obj& fn, const Obj& args) {
    expect(args, PyObj::Tuple);
    const auto& a = args->items;
    if (fn->kind == PyObj::Global && fn->s == "collections.OrderedDict") {
      auto d = make(PyObj::Dict);
      if (!a.empty() && a[0]->kind == PyObj::List) {
        for (const auto& kv : a[0]->items) {
          if (kv->kind != PyObj::Tuple || kv->items.size() != 2) bad("bad OrderedDict item");
          d->dict.emplace_back(kv->items[0], kv->items[1]);
        }
      }
      nestAll(*d);
      return d;
    }
    if (fn->kind == PyObj::Global && fn->s == "torch._utils._rebuild_tensor_v2") {
      if (a.size() < 4 || a[0]->kind != PyObj::Tensor || a[2]->kind != PyObj::Tuple || a[3]->kind != PyObj::Tuple) {
        bad("bad _rebuild_tensor_v2 arguments");
      }
      const torch::Tensor& storage = a[0]->tensor;
      const std::int64_t offset = as_int(a[1]);
      std::vector<std::int64_t> size, stride;
      for (const auto& v : a[2]->items) size.push_back(as_int(v));
      for (const auto& v : a[3]->items) stride.push_back(as_int(v));
      if (size.size() != stride.size() || offset < 0) bad("bad tensor geometry");
      std::int64_t last = offset;
      bool empty = false;
      for (std::size_t k = 0; k < size.size(); ++k) {
        if (size[k] < 0 || stride[k] < 0) bad("bad tensor geometry");
        if (size[k] == 0) empty = true;
        std::int64_t span = 0;  // overflow-checked: sizes and strides come from the file
        if (size[k] > 0 && (__builtin_mul_overflow(size[k] - 1, stride[k], &span) || __builtin_add_overflow(last, span, &last)))
          bad("tensor runs past its storage");
      }
      if (!empty && last >= storage.numel()) bad("tensor runs past its storage");
      auto o = make(PyObj::Tensor);
      o->tensor = empty ? torch::empty(size, storage.options()) : storage.as_strided(size, stride, offset).clone();
      return o;
    }
    // libtorch's pickler (torch::pickle_save) tags typed containers: restore_type_tag(value, type).
    if (fn->kind == PyObj::Global && fn->s.rfind("torch.jit._pickle.", 0) == 0 && !a.empty()) return a[0];
    if (fn->kind == PyObj::Global && (fn->s == "torch._utils._rebuild_parameter" || fn->s == "torch._utils._rebuild_parameter_with_state")) {
      if (a.empty() || a[0]->kind != PyObj::Tensor) bad("bad _rebuild_parameter arguments");
      return a[0];
    }
    auto o = make(PyObj::Object);
    o->items = {fn, args};
    nestAll(*o);
    return o;
  }

  Obj persistent(const Obj& pid) {
    expect(pid, PyObj::Tuple);
    const auto& t = pid->items;
    if (t.size() < 5 || t[0]->kind != PyObj::Str || t[0]->s != "storage" || t[1]->kind != PyObj::Global ||
        t[2]->kind != PyObj::Str) {
      bad("unknown persistent id");
    }
    const std::string& key = t[2]->s;
    if (auto it = storages_.find(key); it != storages_.end()) return it->second;
    static const std::map<std::string, torch::ScalarType> types = {
        {"torch.FloatStorage", torch::kFloat32}, {"torch.DoubleStorage", torch::kFloat64},
        {"torch.HalfStorage", torch::kFloat16},  {"torch.BFloat16Storage", torch::kBFloat16},
        {"torch.LongStorage", torch::kInt64},    {"torch.IntStorage", torch::kInt32},
        {"torch.ShortStorage", torch::kInt16},   {"torch.CharStorage", torch::kInt8},
        {"torch.ByteStorage", torch::kUInt8},    {"torch.BoolStorage", torch::kBool}};
    const auto type = types.find(t[1]->s);
    if (type == types.end()) fail(path_, "unsupported tensor storage type " + t[1]->s);
    const std::int64_t numel = as_int(t[4]);
    const auto rec = zip_.find(prefix_ + "data/" + key);
    if (rec == zip_.end()) fail(path_, "tensor data record " + prefix_ + "data/" + key + " is missing");
    const std::size_t elem = c10::elementSize(type->second);
    if (numel < 0 || static_cast<std::uint64_t>(numel) > rec->second.size / elem) {
      fail(path_, "tensor data record " + key + " is shorter than its " + std::to_string(numel) + " elements");
    }
    auto o = make(PyObj::Tensor);
    o->tensor = torch::empty({numel}, torch::TensorOptions().dtype(type->second));
    std::memcpy(o->tensor.data_ptr(), file_.data() + rec->second.data, static_cast<std::size_t>(numel) * elem);
    storages_[key] = o;
    return o;
  }

  const std::string& file_;
  const std::map<std::string, ZipEntry>& zip_;
  std::string prefix_, path_;
  const unsigned char *p_, *end_, *begin_;
  std::vector<Obj> stack_;
  std::vector<std::size_t> marks_;
  std::unordered_map<std::size_t, Obj> memo_;
  std::map<std::string, Obj> storages_;
};

// Up to 10 keys of a dict, quoted, for error messages.
std::string key_list(const Obj& d) {
  std::string s;
  int i = 0;
  for (const auto& kv : d->dict) {
    if (i++ == 10) {
      s += ", ...";
      break;
    }
    s += (s.empty() ? "" : ", ") + (kv.first->kind == PyObj::Str ? "'" + kv.first->s + "'" : std::string(kind_name(kv.first->kind)));
  }
  return s.empty() ? "none" : s;
}

// d[key] of a dict with string keys, or null.
Obj lookup(const Obj& d, const std::string& key) {
  if (d->kind != PyObj::Dict) return nullptr;
  for (const auto& kv : d->dict) {
    if (kv.first->kind == PyObj::Str && kv.first->s == key) return kv.second;
  }
  return nullptr;
}

// A dict of name -> tensor (a state_dict); non-tensor values are an error naming the key.
TensorMap tensor_dict(const Obj& v, const std::string& path, const std::string& what) {
  if (v->kind != PyObj::Dict) fail(path, what + " is a " + kind_name(v->kind) + ", expected a dict of tensors");
  TensorMap out;
  for (const auto& [k, val] : v->dict) {
    if (k->kind != PyObj::Str) fail(path, what + " has a " + std::string(kind_name(k->kind)) + " key");
    if (val->kind != PyObj::Tensor) fail(path, what + " key '" + k->s + "' holds a " + kind_name(val->kind) + ", not a tensor");
    out[k->s] = val->tensor;
  }
  return out;
}

// root[key], which must exist.
Obj entry(const Obj& root, const std::string& key, const std::string& path, const std::string& format) {
  if (root->kind != PyObj::Dict) fail(path, "a " + format + " checkpoint is a dict with key '" + key + "'; the file holds a " + kind_name(root->kind));
  Obj v = lookup(root, key);
  if (!v) fail(path, "a " + format + " checkpoint has a '" + key + "' entry; this file's keys: " + key_list(root));
  return v;
}

// Reads and unpickles a torch.save file.
Obj read_torch_save(const std::string& path) {
  // A folder or device named as the checkpoint is refused before reading; the zip format's
  // offsets are 32-bit, so no checkpoint this reader accepts is over 4 GiB.
  const std::string bytes = readFileBytes(path, "checkpoint");
  const auto zip = read_zip(bytes, path);
  std::string prefix;
  bool found = false;
  for (const auto& [name, e] : zip) {
    const std::string suffix = "data.pkl";
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        std::count(name.begin(), name.end(), '/') <= 1) {
      prefix = name.substr(0, name.size() - suffix.size());
      found = true;
      break;
    }
  }
  if (!found) fail(path, "a zip archive without data.pkl: not a torch.save file");
  return Unpickler(bytes, zip, prefix, path).load();
}

bool starts_with(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

TensorMap strip_module(TensorMap m) {
  TensorMap out;
  for (auto& [k, v] : m) out[starts_with(k, "module.") ? k.substr(7) : k] = v;
  return out;
}

// The keys under `prefix`, with it removed; `dropped` prefixes (after removal) are left out.
TensorMap select(const TensorMap& m, const std::string& prefix, const std::vector<std::string>& dropped,
                 const std::string& path) {
  TensorMap out;
  for (const auto& [k, v] : m) {
    if (!starts_with(k, prefix)) continue;
    const std::string rest = k.substr(prefix.size());
    bool drop = false;
    for (const auto& d : dropped) drop = drop || starts_with(rest, d);
    if (!drop) out[rest] = v;
  }
  if (out.empty()) {
    fail(path, "no backbone keys under '" + prefix + "' (after removing 'module.'); first key: " +
                   (m.empty() ? std::string("none") : m.begin()->first));
  }
  return out;
}

}  // namespace

CheckpointFormat parseCheckpointFormat(const std::string& name) {
  if (name == "imagenet") return CheckpointFormat::imagenet;
  if (name == "r3m") return CheckpointFormat::r3m;
  if (name == "vip") return CheckpointFormat::vip;
  if (name == "mocov2") return CheckpointFormat::mocov2;
  if (name == "vicreg") return CheckpointFormat::vicreg;
  if (name == "motion") return CheckpointFormat::motion;
  throw std::invalid_argument("unknown checkpoint format '" + name + "' (known: imagenet, r3m, vip, mocov2, vicreg, motion)");
}

std::string to_string(CheckpointFormat f) {
  switch (f) {
    case CheckpointFormat::imagenet: return "imagenet";
    case CheckpointFormat::r3m: return "r3m";
    case CheckpointFormat::vip: return "vip";
    case CheckpointFormat::mocov2: return "mocov2";
    case CheckpointFormat::vicreg: return "vicreg";
    case CheckpointFormat::motion: return "motion";
  }
  return "?";
}

ImportedCheckpoint importCheckpoint(const std::string& path, CheckpointFormat format) {
  const Obj root = read_torch_save(path);
  // The project's own checkpoints (bench pretrain writes them for every objective) load under any
  // prefix, so that mocov2=PATH names a backbone this project pretrained with MoCo v2.
  if (const Obj tag = lookup(root, "format"); tag && tag->kind == PyObj::Str && tag->s == "motionbench-encoder")
    format = CheckpointFormat::motion;
  const std::string fmt = to_string(format);
  ImportedCheckpoint out;
  switch (format) {
    case CheckpointFormat::imagenet: {
      Obj sd = root;
      if (Obj inner = lookup(root, "state_dict")) sd = inner;
      out.backbone = select(strip_module(tensor_dict(sd, path, "the state_dict")), "", {"fc."}, path);
      break;
    }
    case CheckpointFormat::r3m:
      out.backbone = select(strip_module(tensor_dict(entry(root, "r3m", path, fmt), path, "'r3m'")), "convnet.", {}, path);
      break;
    case CheckpointFormat::vip: {
      out.backbone = select(strip_module(tensor_dict(entry(root, "vip", path, fmt), path, "'vip'")), "convnet.", {}, path);
      auto w = out.backbone.find("fc.weight"), b = out.backbone.find("fc.bias");
      if (w == out.backbone.end() || b == out.backbone.end()) fail(path, "a vip checkpoint has module.convnet.fc.weight and .bias");
      out.head_weight = w->second;
      out.head_bias = b->second;
      out.backbone.erase(w);
      out.backbone.erase(b);
      break;
    }
    case CheckpointFormat::mocov2:
      out.backbone = select(strip_module(tensor_dict(entry(root, "state_dict", path, fmt), path, "'state_dict'")), "encoder_q.",
                            {"fc."}, path);
      break;
    case CheckpointFormat::vicreg:
      out.backbone = select(strip_module(tensor_dict(root, path, "the state_dict")), "", {}, path);
      break;
    case CheckpointFormat::motion: {
      const Obj tag = entry(root, "format", path, fmt);
      if (tag->kind != PyObj::Str || tag->s != "motionbench-encoder") fail(path, "'format' is not 'motionbench-encoder'");
      const Obj version = entry(root, "version", path, fmt);
      if (version->kind != PyObj::Int || version->i != 1) fail(path, "unsupported 'version' (this build reads version 1)");
      const Obj size = entry(root, "input_size", path, fmt);
      if (size->kind != PyObj::Int || size->i < 1 || size->i > 4096) fail(path, "'input_size' is not a size in pixels");
      out.input_size = static_cast<int>(size->i);
      out.backbone = tensor_dict(entry(root, "backbone", path, fmt), path, "'backbone'");
      const Obj arch = entry(root, "arch", path, fmt);
      out.arch = inferResnetArch(out.backbone, path);
      if (arch->kind != PyObj::Str || arch->s != out.arch.name()) {
        fail(path, "'arch' says " + (arch->kind == PyObj::Str ? arch->s : std::string(kind_name(arch->kind))) + " but the tensors are a " + out.arch.name());
      }
      break;
    }
  }
  out.arch = inferResnetArch(out.backbone, path);
  // A NaN or infinite weight or statistic gives NaN or all-zero features, which would score as a
  // policy input; a negative variance gives NaN. Both are errors naming the tensor.
  auto checkFinite = [&](const std::string& key, const torch::Tensor& v) {
    const int64_t bad = v.numel() - torch::isfinite(v).sum().item<int64_t>();
    if (bad > 0)
      fail(path, "tensor '" + key + "' has " + std::to_string(bad) + " non-finite values (NaN or infinity) of " +
                     std::to_string(v.numel()));
  };
  for (auto& [k, v] : out.backbone) {
    if (!v.is_floating_point()) continue;
    v = v.to(torch::kFloat32);
    checkFinite(k, v);
    if (k.size() >= 12 && k.compare(k.size() - 12, 12, ".running_var") == 0) {
      const int64_t negative = (v < 0).sum().item<int64_t>();
      if (negative > 0) fail(path, "tensor '" + k + "' has " + std::to_string(negative) + " negative variances");
    }
  }
  if (out.head_weight.defined()) {
    if (out.head_weight.dim() != 2 || out.head_weight.size(1) != out.arch.featureDim() || out.head_bias.dim() != 1 ||
        out.head_bias.size(0) != out.head_weight.size(0)) {
      std::ostringstream s;
      s << "shape mismatch for the head fc: weight " << out.head_weight.sizes() << ", bias " << out.head_bias.sizes()
        << "; expected [out, " << out.arch.featureDim() << "] and [out]";
      fail(path, s.str());
    }
    out.head_weight = out.head_weight.to(torch::kFloat32);
    out.head_bias = out.head_bias.to(torch::kFloat32);
    checkFinite("module.convnet.fc.weight", out.head_weight);
    checkFinite("module.convnet.fc.bias", out.head_bias);
  }
  return out;
}

}  // namespace mb
