// Beyond the paper: a minimal ZIP writer (method 0, "stored"; no ZIP64) for
// the 3MF package. Entries keep their order; timestamps are fixed
// (1980-01-01 00:00) so the bytes depend on the contents only.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cadseg::io {

// CRC-32 (IEEE 802.3, the one ZIP uses) of data.
uint32_t crc32(std::string_view data);

// entries: (name, bytes). Throws cadseg::Error when an entry or the archive
// would need ZIP64 (4 GiB or 65,535 entries).
std::string zipStore(const std::vector<std::pair<std::string, std::string>>& entries);

}  // namespace cadseg::io
