#pragma once

namespace hil::plant {

// Index of a wheel (or anything that comes in a left/right pair).
enum Side : int { kLeft = 0, kRight = 1 };

}  // namespace hil::plant
