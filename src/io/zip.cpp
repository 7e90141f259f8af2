// Beyond the paper: ZIP container (stored entries) for 3MF (PKWARE APPNOTE 4.3.7, 4.3.16).
#include "io/zip.h"

#include <array>

#include "cadseg/error.h"

namespace cadseg::io {
namespace {

std::array<uint32_t, 256> crcTable() {
  std::array<uint32_t, 256> t{};
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}

void put16(std::string& s, uint32_t v) {
  s += char(v & 0xFF);
  s += char((v >> 8) & 0xFF);
}
void put32(std::string& s, uint32_t v) {
  put16(s, v & 0xFFFF);
  put16(s, v >> 16);
}

constexpr uint32_t kDosDate = (0 << 9) | (1 << 5) | 1;  // 1980-01-01
constexpr uint32_t kDosTime = 0;

// The fields local and central headers share: version needed .. name length.
void common(std::string& s, uint32_t crc, uint32_t size, size_t name_len) {
  put16(s, 20);  // version needed: 2.0
  put16(s, 0);   // flags
  put16(s, 0);   // method: stored
  put16(s, kDosTime);
  put16(s, kDosDate);
  put32(s, crc);
  put32(s, size);  // compressed
  put32(s, size);  // uncompressed
  put16(s, uint32_t(name_len));
  put16(s, 0);  // extra length
}

}  // namespace

uint32_t crc32(std::string_view data) {
  static const std::array<uint32_t, 256> table = crcTable();
  uint32_t c = 0xFFFFFFFFu;
  for (const char ch : data) c = table[(c ^ uint8_t(ch)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string zipStore(const std::vector<std::pair<std::string, std::string>>& entries) {
  constexpr uint64_t kMax = 0xFFFFFFFFull;
  if (entries.size() >= 0xFFFF) throw Error("zip: too many entries for a ZIP without ZIP64");
  std::string out, central;
  for (const auto& [name, data] : entries) {
    if (data.size() >= kMax || out.size() >= kMax)
      throw Error("zip: '" + name + "' would need ZIP64 (over 4 GiB); export a smaller mesh or another format");
    const uint32_t crc = crc32(data), size = uint32_t(data.size()), offset = uint32_t(out.size());
    put32(out, 0x04034b50);
    common(out, crc, size, name.size());
    out += name;
    out += data;
    put32(central, 0x02014b50);
    put16(central, 20);  // version made by: 2.0, MS-DOS attributes
    common(central, crc, size, name.size());
    put16(central, 0);  // comment length
    put16(central, 0);  // disk number
    put16(central, 0);  // internal attributes
    put32(central, 0);  // external attributes
    put32(central, offset);
    central += name;
  }
  if (out.size() + central.size() >= kMax) throw Error("zip: archive would need ZIP64 (over 4 GiB)");
  const uint32_t cd_offset = uint32_t(out.size());
  out += central;
  put32(out, 0x06054b50);
  put16(out, 0);
  put16(out, 0);
  put16(out, uint32_t(entries.size()));
  put16(out, uint32_t(entries.size()));
  put32(out, uint32_t(central.size()));
  put32(out, cd_offset);
  put16(out, 0);  // comment length
  return out;
}

}  // namespace cadseg::io
