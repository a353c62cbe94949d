// Strong ids for catalogue rows, in the base folder so that the ranking and
// the rig match can name a catalogue damper without depending on SQLite.
#pragma once

#include <cstdint>

namespace dampsel {

struct DamperId {
  int64_t value = 0;
};
struct SettingId {
  int64_t value = 0;
};

}  // namespace dampsel
