#include "firmware/targets/stm32f4/semihosting.hpp"

namespace stm32 {
namespace {

constexpr int kSysWrite0 = 0x04;
constexpr int kSysExitExtended = 0x20;
constexpr unsigned kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit

int semihost(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void hostWrite(const char* text) { semihost(kSysWrite0, text); }

void hostExit(int code) {
  const unsigned block[2] = {kApplicationExit, static_cast<unsigned>(code)};
  semihost(kSysExitExtended, block);
  for (;;) asm volatile("wfi");  // not reached under QEMU
}

const char* decimal(unsigned long value, char (&buf)[24]) {
  char* p = buf + sizeof buf - 1;
  *p = '\0';
  do {
    *--p = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  return p;
}

const char* hex(unsigned long value, char (&buf)[24]) {
  char* p = buf + sizeof buf - 1;
  *p = '\0';
  for (int i = 0; i < 8; ++i, value >>= 4) *--p = "0123456789ABCDEF"[value & 0xF];
  *--p = 'x';
  *--p = '0';
  return p;
}

}  // namespace stm32
