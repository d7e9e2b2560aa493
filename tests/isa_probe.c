/* isa_probe.c -- prints the ISA the dispatcher picked (tmk_isa_name of tmk_isa_active), for emulator runs. */
#include <stdio.h>
#include "tmk.h"

int main(void)
{
    printf("%s\n", tmk_isa_name(tmk_isa_active()));
    return 0;
}
