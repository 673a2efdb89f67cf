// Host loops over all boundary elements for gamma and grad gamma (boundary/IntegralGamma.h).
#include "boundary/IntegralGamma.h"

#include <algorithm>

namespace sph {

namespace {

// True when no point of element s lies within the support of x: the distance from x to the
// element's centre minus the element's own radius about its centre.
template <int D>
bool outOfReach(const IntegralKernel<D>& K, const Vec<D>& x, const BoundaryElementSet<D>& e,
                std::size_t s) {
    Real radius = 0;
    for (int k = 0; k < D; ++k) radius = std::max(radius, norm(e.vertices[s][k] - e.centre[s]));
    return norm(x - e.centre[s]) - radius >= K.R;
}

} // namespace

template <int D>
Real gammaAt(const IntegralKernel<D>& K, const Vec<D>& x, const BoundaryElementSet<D>& e) {
    Real defect = 0;
    for (std::size_t s = 0; s < e.size(); ++s) {
        if (outOfReach(K, x, e, s)) continue;
        defect += gammaDefectElement<D>(K, x, e.vertices[s].data(), e.normal[s]);
    }
    return 1 - defect;
}

template <int D>
Vec<D> gradGammaAt(const IntegralKernel<D>& K, const Vec<D>& x, const BoundaryElementSet<D>& e) {
    Vec<D> g = Vec<D>::zero();
    for (std::size_t s = 0; s < e.size(); ++s) {
        if (outOfReach(K, x, e, s)) continue;
        g += gradGammaElement<D>(K, x, e.vertices[s].data(), e.normal[s]);
    }
    return g;
}

template Real gammaAt<2>(const IntegralKernel<2>&, const Vec<2>&, const BoundaryElementSet<2>&);
template Real gammaAt<3>(const IntegralKernel<3>&, const Vec<3>&, const BoundaryElementSet<3>&);
template Vec<2> gradGammaAt<2>(const IntegralKernel<2>&, const Vec<2>&, const BoundaryElementSet<2>&);
template Vec<3> gradGammaAt<3>(const IntegralKernel<3>&, const Vec<3>&, const BoundaryElementSet<3>&);

} // namespace sph
