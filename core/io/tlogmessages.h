#pragma once

// The MAVLink messages a telemetry log's CRC can be checked for: per message id its CRC_EXTRA and its
// payload length without and with the extension fields (MAVLink serialisation: a MAVLink 2 payload may
// be cut after its last non-zero byte; the receiver extends it with zeros to the full length).

#include <cstdint>

namespace skytrace {

struct MavlinkMessageInfo
{
    std::uint32_t id = 0;
    std::uint8_t crcExtra = 0;
    std::uint8_t baseLength = 0; // bytes of the fields before <extensions/>
    std::uint8_t length = 0; // with the extensions
};

// The message of an id, or nullptr when its definition is not known (its CRC cannot be checked).
const MavlinkMessageInfo *mavlinkMessageInfo(std::uint32_t id) noexcept;

} // namespace skytrace
