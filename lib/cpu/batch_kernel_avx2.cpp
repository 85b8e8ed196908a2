// CPU stage: the batch kernel compiled for the avx2 instruction set (flags set in CMakeLists.txt).
#define FFL_KERNEL_NAMESPACE isa_avx2
#include "batch_kernel-inl.h"

namespace ffl {
IsaKernels kernels_avx2(Tier tier, bool lighting) { return isa_avx2::kernels(tier, lighting); }
}  // namespace ffl
