# Instruction-set flags for the project's own targets (docs/performance.md,
# "## SDG tent solve": AVX2 + FMA make the p = 1 tent solve ~20 % and p = 2
# ~30 % faster). sdgfrac_arch_flags(<target>) adds -march=${SDGFRAC_ARCH}.
#
# SDGFRAC_ARCH: the -march value, empty for the compiler's default (SSE2 on
# x86-64). Default: x86-64-v3 (AVX2, FMA, BMI1/2, F16C, MOVBE) when the
# compiler accepts it AND the CPU of the build machine runs it; else empty.
# The binaries then need such a CPU: configure with -DSDGFRAC_ARCH= for
# portable ones (e.g. a cluster with older nodes).
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)

if(NOT DEFINED SDGFRAC_ARCH)
  set(_sdgfrac_arch_default "")
  check_cxx_compiler_flag(-march=x86-64-v3 SDGFRAC_COMPILER_ACCEPTS_X86_64_V3)
  if(SDGFRAC_COMPILER_ACCEPTS_X86_64_V3 AND NOT CMAKE_CROSSCOMPILING)
    # Compiled without the flag, so that it runs (and answers) on any x86-64.
    check_cxx_source_runs([=[
      int main() {
        __builtin_cpu_init();
        const bool ok = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                        __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
        return ok ? 0 : 1;
      }]=] SDGFRAC_BUILD_CPU_HAS_AVX2_FMA)
    if(SDGFRAC_BUILD_CPU_HAS_AVX2_FMA)
      set(_sdgfrac_arch_default x86-64-v3)
    endif()
  endif()
  set(SDGFRAC_ARCH "${_sdgfrac_arch_default}" CACHE STRING
      "-march value for sdgfrac's targets (empty: compiler default)")
endif()

if(SDGFRAC_ARCH)
  message(STATUS "sdgfrac: -march=${SDGFRAC_ARCH}")
else()
  message(STATUS "sdgfrac: no -march flag (compiler default instruction set)")
endif()

function(sdgfrac_arch_flags target)
  if(SDGFRAC_ARCH)
    target_compile_options(${target} INTERFACE -march=${SDGFRAC_ARCH})
  endif()
endfunction()
