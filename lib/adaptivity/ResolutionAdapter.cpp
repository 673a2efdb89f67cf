#include "adaptivity/ResolutionAdapter.h"

#include <algorithm>

namespace sph {

namespace {

StencilType stencilType(const std::string& name) { return makeSplittingStencil(name).type; }

} // namespace

template <int D>
ResolutionAdapter<D>::ResolutionAdapter(const RefinementSettings& s, KernelType kernel, Real /*h0*/, Real support0,
                                        Real baseMass)
    : regions_(s.regions), coalesce_(s.coalescing), maxLevel_(s.maxLevel), margin_(support0) {
    const StencilType type = stencilType(s.stencil);
    plan_ = s.eps > 0 ? makeSplittingPlan(type, s.eps, s.alpha) : makeSplittingPlan(type);
    coalescing_.kernel = kernel;
    coalescing_.baseMass = baseMass;
    coalescing_.daughters = plan_.stencil.size();
}

template <int D>
AdaptCounts ResolutionAdapter<D>::adapt(ParticleSet<D>& P, Real t, const std::vector<std::int64_t>& excludedIds) {
    AdaptCounts counts;
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    auto nextIdOf = [&]() {
        std::int64_t m = -1;
        for (auto id : P.id) m = std::max(m, id);
        for (auto id : excludedIds) m = std::max(m, id);
        return m + 1;
    };
    const std::size_t n = P.size();
    flag_.assign(n, 0);
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (P.type[i] != fluid || P.level[i] >= maxLevel_) continue;
        const bool s = P.level[i] < regions_.targetLevel(P.x[i], t, 0);
        flag_[i] = s;
        any = any || s;
    }
    std::int64_t nextId = 0;
    if (any) {
        nextId = nextIdOf();
        counts.splits = splitParticles(P, flag_, plan_, nextId);
    }
    if (!coalesce_) return counts;
    const std::size_t n2 = P.size();
    flag_.assign(n2, 0);
    any = false;
    for (std::size_t i = 0; i < n2; ++i) {
        if (P.type[i] != fluid || P.level[i] == 0) continue;
        const bool c = P.level[i] > regions_.targetLevel(P.x[i], t, margin_);
        flag_[i] = c;
        any = any || c;
    }
    if (any) {
        nextId = nextIdOf();
        counts.merges = coalesceParticles(P, flag_, coalescing_, nextId).pairs;
    }
    return counts;
}

template <int D>
std::vector<std::size_t> ResolutionAdapter<D>::levelCounts(const ParticleSet<D>& P) const {
    std::vector<std::size_t> c(static_cast<std::size_t>(maxLevel_) + 1, 0);
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == fluid) ++c[std::min<std::size_t>(static_cast<std::size_t>(std::max<int>(P.level[i], 0)), c.size() - 1)];
    return c;
}

template class ResolutionAdapter<2>;
template class ResolutionAdapter<3>;

} // namespace sph
