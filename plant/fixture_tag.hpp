#pragma once
// What a Box2D fixture is, packed into its user-data word: the kind in the high half, the
// index (ball id, obstacle index, wall side) in the low half. Internal to plant/.

#include <cstdint>

#include <box2d/b2_fixture.h>

namespace hil::plant {

static_assert(sizeof(std::uintptr_t) >= 8, "the tag packs two 32-bit halves into a pointer-sized word");

enum class FixtureKind : std::uint32_t { None = 0, Wall, Obstacle, Ball, ChassisBody, Brush };

struct FixtureTag {
  FixtureKind kind = FixtureKind::None;
  std::uint32_t index = 0;

  std::uintptr_t pack() const {
    return (static_cast<std::uintptr_t>(kind) << 32) | static_cast<std::uintptr_t>(index);
  }
  static FixtureTag of(b2Fixture* f) {
    const std::uintptr_t p = f->GetUserData().pointer;
    return {static_cast<FixtureKind>(p >> 32), static_cast<std::uint32_t>(p & 0xffffffffu)};
  }
};

}  // namespace hil::plant
