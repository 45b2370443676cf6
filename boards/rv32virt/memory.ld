MEMORY
{
    RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 256K
}
INCLUDE boards/arch/riscv/sections.ld
