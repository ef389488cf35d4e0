#pragma once
// ARM semihosting, as QEMU implements it with `-semihosting-config enable=on,target=native`:
// text to the host's console and the program's exit status. Without that option a semihosting
// call is a BKPT that faults, so QEMU always runs under a timeout.

namespace stm32 {

void hostWrite(const char* text);      // SYS_WRITE0: a NUL-terminated string
[[noreturn]] void hostExit(int code);  // SYS_EXIT_EXTENDED: QEMU exits with `code`

// Decimal and hexadecimal text without printf (which would pull in newlib's stdio and a heap).
const char* decimal(unsigned long value, char (&buf)[24]);
const char* hex(unsigned long value, char (&buf)[24]);

}  // namespace stm32
