// CPU stage: the batch kernel compiled for the avx512 instruction set (flags set in CMakeLists.txt).
#define FFL_KERNEL_NAMESPACE isa_avx512
#include "batch_kernel-inl.h"

namespace ffl {
IsaKernels kernels_avx512(Tier tier, bool lighting) { return isa_avx512::kernels(tier, lighting); }
}  // namespace ffl
