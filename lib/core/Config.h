#pragma once
// Build-wide basics shared by host and (later) CUDA code.

#if defined(__CUDACC__)
#define SPH_HOST_DEVICE __host__ __device__
#else
#define SPH_HOST_DEVICE
#endif

namespace sph {

// One floating-point type for the whole state. Double keeps long still-water runs
// (tens of thousands of steps) free of position round-off drift and makes restarts
// bit-exact through HDF5.
using Real = double;

} // namespace sph
