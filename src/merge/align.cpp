// Least-squares alignment (Umeyama, Eigen) with an optional RANSAC over pairs of pairs.
#include "osmag/merge/align.hpp"

// GCC 12 reports a false -Wstringop-overread inside Eigen's SSE stores when umeyama is
// inlined into 2-row matrices (a known GCC issue, not a bug of Eigen's or ours).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace osmag::merge {
namespace {

Similarity fit(const std::vector<PointPair>& pairs, const std::vector<std::size_t>& use, bool with_scale) {
    Eigen::Matrix2Xd b(2, use.size()), a(2, use.size());
    for (std::size_t k = 0; k < use.size(); ++k) {
        b.col(Eigen::Index(k)) << pairs[use[k]].b.x, pairs[use[k]].b.y;
        a.col(Eigen::Index(k)) << pairs[use[k]].a.x, pairs[use[k]].a.y;
    }
    const Eigen::Matrix3d m = Eigen::umeyama(b, a, with_scale);
    Similarity t;
    const double s = std::sqrt(std::abs(m.topLeftCorner<2, 2>().determinant()));
    t.scale = with_scale ? s : 1.0;
    t.rotation = std::atan2(m(1, 0), m(0, 0));
    t.tx = m(0, 2);
    t.ty = m(1, 2);
    return t;
}

double residual(const Similarity& t, const PointPair& pair) {
    const auto p = t.apply(pair.b);
    return std::hypot(p.x - pair.a.x, p.y - pair.a.y);
}

void require_spread(const std::vector<PointPair>& pairs, const std::vector<std::size_t>& use, bool with_scale) {
    const auto spread = [&](bool of_b) {
        double mx = 0, my = 0;
        for (const auto k : use) mx += (of_b ? pairs[k].b.x : pairs[k].a.x), my += (of_b ? pairs[k].b.y : pairs[k].a.y);
        mx /= double(use.size()), my /= double(use.size());
        double far = 0;
        for (const auto k : use) {
            const auto& p = of_b ? pairs[k].b : pairs[k].a;
            far = std::max(far, std::hypot(p.x - mx, p.y - my));
        }
        return far;
    };
    if (spread(true) < 1e-9)
        throw AlignError("the points of B all coincide: a rotation needs two distinct points");
    if (with_scale && spread(false) < 1e-9)
        throw AlignError("the points of A all coincide: a scale needs two distinct points");
}

// The candidate from the trial pair (i, j) with the most inliers (then the smallest sum
// of their residuals).
std::vector<std::size_t> ransac_inliers(const std::vector<PointPair>& pairs, const AlignOptions& options) {
    const std::size_t n = pairs.size();
    std::vector<std::size_t> best;
    double best_sum = 0;
    std::uint64_t state = 0x9e3779b97f4a7c15ULL;
    const bool every = n * (n - 1) / 2 <= options.max_trials;
    std::size_t i = 0, j = 1;
    for (std::size_t trial = 0; trial < options.max_trials; ++trial) {
        if (every) {
            if (i >= n - 1) break;
        } else {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            i = std::size_t(state >> 33) % n;
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            j = std::size_t(state >> 33) % n;
        }
        const auto pb = pairs[i].b, qb = pairs[j].b;
        if (i != j && std::hypot(pb.x - qb.x, pb.y - qb.y) > 1e-9) {
            const Similarity t = fit(pairs, {i, j}, options.with_scale);
            std::vector<std::size_t> in;
            double sum = 0;
            for (std::size_t k = 0; k < n; ++k)
                if (const double r = residual(t, pairs[k]); r <= options.inlier_threshold_m) in.push_back(k), sum += r;
            if (in.size() > best.size() || (in.size() == best.size() && sum < best_sum)) best = in, best_sum = sum;
        }
        if (every && ++j == n) ++i, j = i + 1;
    }
    return best;
}

// Beyond the Earth's circumference a coordinate is not a map's; bounding it keeps the sums
// of squares in the fit far from overflow (100,000 pairs of 4e7 m sum to about 1e20).
constexpr double kMaxCoordinateM = 4e7;

void require_finite(const Similarity& t) {
    if (!std::isfinite(t.rotation) || !std::isfinite(t.scale) || !std::isfinite(t.tx) || !std::isfinite(t.ty) ||
        !(t.scale > 0))
        throw AlignError("the fit is numerically degenerate (the points are too close together for their distance "
                         "from the origin): check the pairs");
}

}  // namespace

model::LocalPoint Similarity::apply(model::LocalPoint p) const noexcept {
    const double c = std::cos(rotation), s = std::sin(rotation);
    return {scale * (c * p.x - s * p.y) + tx, scale * (s * p.x + c * p.y) + ty};
}

AlignResult estimate_alignment(const std::vector<PointPair>& pairs, const AlignOptions& options) {
    if (pairs.size() < 2) throw AlignError("need at least 2 pairs of points, not " + std::to_string(pairs.size()));
    for (const auto& p : pairs) {
        if (!std::isfinite(p.a.x) || !std::isfinite(p.a.y) || !std::isfinite(p.b.x) || !std::isfinite(p.b.y))
            throw AlignError("a pair has a coordinate that is not a finite number");
        if (std::max({std::abs(p.a.x), std::abs(p.a.y), std::abs(p.b.x), std::abs(p.b.y)}) > kMaxCoordinateM)
            throw AlignError("a pair has a coordinate more than 40,000 km from its map's origin: not a point of a map "
                             "(are the columns metres of the local frame?)");
    }
    if (options.robust && !(options.inlier_threshold_m > 0))
        throw AlignError("the inlier threshold must be a positive number of metres");
    std::vector<std::size_t> use(pairs.size());
    std::iota(use.begin(), use.end(), std::size_t{0});
    require_spread(pairs, use, options.with_scale);
    if (options.robust) {
        use = ransac_inliers(pairs, options);
        if (use.size() < 2)
            throw AlignError("no two pairs agree within " + std::to_string(options.inlier_threshold_m) +
                             " m: no transform to refine (check the pairs, or raise --threshold)");
        require_spread(pairs, use, options.with_scale);
    }
    AlignResult result;
    result.transform = fit(pairs, use, options.with_scale);
    if (options.robust) {  // one refinement: the inliers of the refit
        std::vector<std::size_t> again;
        for (std::size_t k = 0; k < pairs.size(); ++k)
            if (residual(result.transform, pairs[k]) <= options.inlier_threshold_m) again.push_back(k);
        if (again.size() >= 2 && again != use) {
            use = again;
            require_spread(pairs, use, options.with_scale);
            result.transform = fit(pairs, use, options.with_scale);
        }
    }
    require_finite(result.transform);
    result.inliers.assign(pairs.size(), false);
    for (const auto k : use) result.inliers[k] = true;
    double sum2 = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        result.residuals.push_back(residual(result.transform, pairs[k]));
        if (result.inliers[k]) sum2 += result.residuals.back() * result.residuals.back();
    }
    result.inlier_count = use.size();
    result.rms = std::sqrt(sum2 / double(use.size()));
    return result;
}

void move_document(io::Document& b, const model::LocalFrame& b_frame, const model::LocalFrame& a_frame,
                   const Similarity& transform) {
    for (auto& node : b.nodes) {
        if (!node.valid_coordinates) continue;
        const auto geo = a_frame.to_geo(transform.apply(b_frame.to_local(node.lat, node.lon)));
        node.lat = geo.lat;
        node.lon = geo.lon;
    }
}

}  // namespace osmag::merge
