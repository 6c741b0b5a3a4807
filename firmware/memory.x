/* QEMU mps2-an386 (Cortex-M4F, AN386): 4 MiB of code memory at 0 and 4 MiB of SRAM at
   0x2000_0000. The lengths are kept to what a mid-range M4F part has, so an image that
   would not fit one fails to link. On a real board, take these from its datasheet. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 1024K
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}
