// CPU stage: the batch kernel compiled for the baseline instruction set (flags set in CMakeLists.txt).
#define FFL_KERNEL_NAMESPACE isa_baseline
#include "batch_kernel-inl.h"

namespace ffl {
IsaKernels kernels_baseline(Tier tier, bool lighting) { return isa_baseline::kernels(tier, lighting); }
}  // namespace ffl
