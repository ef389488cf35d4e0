#pragma once
// Code generation from a DBC (`hil_dbc generate`): the naming and type rules shared by the
// generators, the model they read, and the generators themselves — C++ for firmware/core and
// users' firmware (codegen_cpp.cpp), plain C99 (codegen_c.cpp), the bench's group table and
// typed views (codegen_bench.cpp). Firmware code is single precision only (a Cortex-M4F has no
// double-precision FPU), heap-free and exception-free. A DBC the rules cannot serve exactly is
// rejected with a DbcError naming the file, the line and the signal, never generated wrongly.
//
// Naming: DBC names split into words at '_', at a lower-case letter or digit followed by an
// upper-case one and before the last capital of an acronym ("ULeft" → U, Left). Structs and
// types are the CamelCase of the words (WHEEL_CMD → WheelCmd), fields their snake_case
// (LeftTargetRpm → left_target_rpm); a name that is a C or C++ keyword gets a trailing '_'.
//
// Types, per signal (FieldKind):
//   integer with a value table        → Enum: the raw value as an enumeration (C: integer + #defines)
//   1-bit unsigned, factor 1, offset 0 → Bool
//   factor 1, offset 0                → Integer: the smallest of (u)int8/16/32/64 holding the bits
//   scaled, <= 24 raw bits            → Scaled: float, physical = raw·factor + offset in float
//                                        (float holds every such raw value exactly)
//   scaled, > 24 raw bits             → Raw: the raw integer, named NAME_raw, with its factor as
//                                        a constant (a float could not hold the value)
//   IEEE float (SIG_VALTYPE_ 1)       → Float32: float, physical = value·factor + offset
// Packing a float rounds (value − offset)/factor to the nearest step in float (ties to even),
// saturates at the field's raw range and sends NaN as the lowest raw value; integers are cut
// to their bits. Rejected: IEEE double signals, CAN FD messages (more than 8 bytes), a
// multiplexor that is not an unsigned integer, names that collide after the rules above.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/dbc.hpp"

namespace hil::fwif::codegen {

// ---- naming ---------------------------------------------------------------------------------

std::vector<std::string> words(std::string_view name);
std::string camelCase(std::string_view name);       // "WHEEL_CMD" → "WheelCmd", "no fix" → "NoFix"
std::string snakeCase(std::string_view name);       // "LeftTargetRpm" → "left_target_rpm"
std::string upperSnakeCase(std::string_view name);  // "RtkFixed" → "RTK_FIXED"
bool isKeyword(std::string_view name);              // C99 or C++20
std::string notKeyword(std::string name);           // "default" → "default_"

// ---- the model ------------------------------------------------------------------------------

enum class FieldKind : std::uint8_t { Bool, Enum, Integer, Scaled, Raw, Float32 };

struct IntType {
  int bits = 8;  // 8, 16, 32 or 64
  bool is_signed = false;
};
IntType smallestInt(int bits, bool is_signed);

struct EnumValue {
  std::string name;  // CamelCase of the description, unique in its enumeration
  std::int64_t raw = 0;
  std::string description;
};

struct Field {
  const Signal* signal = nullptr;
  std::string name;   // snake_case; "_raw" appended for FieldKind::Raw
  std::string camel;  // CamelCase of the signal: the enum type and constant names
  FieldKind kind = FieldKind::Integer;
  IntType raw_type;   // the raw bits' smallest integer type (the field's type for integers)
  std::vector<EnumValue> values;  // FieldKind::Enum
  // Where the raw value sits in the payload read as one 64-bit word: little-endian for Intel
  // signals, big-endian (byte 0 most significant) for Motorola ones; the LSB is `shift` bits up.
  int shift = 0;
  int mux = -1;  // index of the multiplexor among the message's fields; -1: always present
  std::int64_t mux_value = 0;

  bool isMultiplexor() const { return signal->is_multiplexor && !signal->mux_value; }
};

// Which constants a field gets: its factor (and offset) where it is scaled, its physical range
// where the DBC gives one (for integers only where it is narrower than the bits can hold).
struct FieldConstants {
  bool factor = false, offset = false, float_range = false, int_range = false;
};
FieldConstants constantsOf(const Field& f);
bool isScaled(const Signal& s);  // factor != 1 or offset != 0

struct MessageModel {
  const Message* message = nullptr;
  std::string camel;  // WheelCmd
  std::string snake;  // wheel_cmd
  int cycle_ms = 0;   // GenMsgCycleTime; 0: not periodic
  std::vector<Field> fields;  // in the DBC's order

  bool multiplexed() const;  // some signal is present only for one multiplexor value
  // The multiplexor first (what it selects is packed or parsed only when selected), then the
  // other signals in the DBC's order.
  std::vector<const Field*> packOrder() const;
};

struct Model {
  std::string source;  // the DBC's file name as given, for comments
  std::vector<MessageModel> messages;  // in the DBC's order
};

// What the generated code needs helpers for.
struct Usage {
  bool intel = false, motorola = false, get_signed = false, scaled = false, float32 = false;
};
Usage usage(const Model& model);
// The text of a generated source's helper functions, in one language; those no message needs
// are left out (an unused one would trip -Wunused-function in a -Werror build).
struct HelperTexts {
  const char *mask, *word_le, *word_be, *bits, *get_signed, *to_raw, *float_bits;
};
std::string helperText(const Model& model, const HelperTexts& texts);

// Throws DbcError(file, line, 1, reason) for what the rules above reject.
Model buildModel(const Dbc& dbc, const std::string& source);
// The enumerators of a signal's value table, named uniquely; throws DbcError for a value the
// signal's bits cannot hold.
std::vector<EnumValue> enumValues(const Message& m, const Signal& s, const std::string& source);

// ---- text helpers ---------------------------------------------------------------------------

// A float literal ("0.1f", "-32768.0f") that reads back as float(v) exactly.
std::string floatLiteral(double v);
// " + offset" / " - offset" as a float term; "" for 0.
std::string offsetTerm(double offset);
// An integer literal of the value, valid in C and C++ even for INT64_MIN.
std::string intLiteral(std::int64_t v);
std::string hexLiteral(std::uint64_t v, int digits);
// One line of text safe inside a // or /* */ comment.
std::string commentText(std::string_view text);
std::string baseName(const std::string& path);
// The raw values a signal's bits can hold (integer signals).
double rawMin(const Signal& s);
double rawMax(const Signal& s);

// ---- the generators -------------------------------------------------------------------------

struct GeneratedFile {
  std::string name;  // file name, no directory
  std::string text;
};

struct CppOptions {
  std::string name = "messages";  // NAME.hpp and NAME.cpp
  std::string ns = "msg";         // namespace of the generated code ("fw::msg")
  std::string include_prefix;     // NAME.cpp includes "<include_prefix>/NAME.hpp"
  std::string frame_header = "firmware/core/frame.hpp";  // defines fw::Frame
};
std::vector<GeneratedFile> generateCpp(const Dbc& dbc, const std::string& source, const CppOptions& options);

struct COptions {
  std::string prefix;  // of every name: PREFIX_wheel_cmd_t, PREFIX_wheel_cmd_pack, PREFIX_WHEEL_CMD_...
  std::string name;    // NAME.h and NAME.c; the prefix when empty
};
std::vector<GeneratedFile> generateC(const Dbc& dbc, const std::string& source, const COptions& options);

struct BenchOptions {
  std::string name = "bench_groups";  // NAME.hpp, NAME.cpp, NAME_views.hpp
  std::string bench_node = "Bench";   // messages it sends go to the firmware
};
// Reads the bench names from the attributes HilGroup (message), HilSignal and HilUnit (signal).
std::vector<GeneratedFile> generateBench(const Dbc& dbc, const std::string& source, const BenchOptions& options);

}  // namespace hil::fwif::codegen
