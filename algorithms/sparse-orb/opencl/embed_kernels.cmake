# Writes the OpenCL source IN as a C++ raw string constant into OUT.
file(READ ${IN} source)
file(WRITE ${OUT} "// Generated from orb_kernels.cl; do not edit.\n#pragma once\n"
     "inline constexpr const char kOrbKernelsSource[] = R\"ORBCL(${source})ORBCL\";\n")
