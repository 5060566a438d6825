// CRC-32 (IEEE 802.3 / zlib polynomial 0xEDB88320, reflected, initial and final XOR
// 0xFFFFFFFF; check value of "123456789" = 0xCBF43926), table-driven, 8 bytes per
// round. Incremental: crc32(b, crc32(a)) == crc32(a + b). Used for checkpoint
// payloads and the model fingerprint of a solver snapshot.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace rw {

std::uint32_t crc32(std::span<const std::byte> data, std::uint32_t previous = 0);

}  // namespace rw
