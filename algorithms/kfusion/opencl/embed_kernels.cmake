# Writes the OpenCL source IN as a C++ raw string constant into OUT.
file(READ ${IN} source)
file(WRITE ${OUT} "// Generated from kfusion_kernels.cl; do not edit.\n#pragma once\n"
     "inline constexpr const char kKfusionKernelsSource[] = R\"KFUSIONCL(${source})KFUSIONCL\";\n")
