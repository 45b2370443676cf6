/* sections.ld - RISC-V boards that load the whole image into RAM (QEMU virt
 * with -bios none). A board's memory.ld defines RAM and INCLUDEs this. */
ENTRY(_start)

SECTIONS
{
    .text : {
        KEEP(*(.text.start))
        *(.text*)
    } > RAM
    .rodata : { *(.rodata*) *(.srodata*) } > RAM
    .data : {
        *(.data*)
        __global_pointer$ = . + 0x800;
        *(.sdata*)
    } > RAM
    .bss (NOLOAD) : {
        . = ALIGN(4);
        _sbss = .;
        *(.sbss*)
        *(.bss*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM
    _estack = ORIGIN(RAM) + LENGTH(RAM);
}
