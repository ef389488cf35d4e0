/* STM32F407VG as QEMU's netduinoplus2 maps it: 1 MiB of flash at 0x08000000, 128 KiB of SRAM at
   0x20000000 (QEMU maps 192 KiB; the F407's main SRAM is 128 KiB, and its CCM, unmapped in QEMU,
   is not used). The stack sits at the top of SRAM and grows down towards the heap-free .bss. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

_stack_size = 16K;
_estack = ORIGIN(RAM) + LENGTH(RAM);  /* the initial stack pointer */
_sstack = _estack - _stack_size;      /* the lowest address the stack may reach */
ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : { *(.text*) *(.glue_7) *(.glue_7t) KEEP(*(.init)) KEEP(*(.fini)) } > FLASH
  .rodata : { *(.rodata*) } > FLASH
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx*) __exidx_end = .; } > FLASH
  .init_array : { __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .; } > FLASH
  .data : { _sdata = .; *(.data*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
  _sidata = LOADADDR(.data);
  .bss (NOLOAD) : { _sbss = .; *(.bss*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
  /* Between the end of .bss and the stack's limit nothing lives: there is no heap. */
  ASSERT(_ebss <= _sstack, "data, bss and the stack do not fit in SRAM")
}
