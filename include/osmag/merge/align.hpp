// Aligning one map to another (`osmag align`, docs/merge.md): a map from SLAM has its own
// frame and a guessed georeference. From pairs of corresponding points, the rigid (or,
// with scale, similarity) transform that maps B onto A best in least squares (Umeyama's
// method, with Eigen), optionally robust against wrong pairs (RANSAC over every pair of
// pairs, then a refit on the inliers); then every node of B moved through it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "osmag/io/document.hpp"
#include "osmag/model/frame.hpp"

namespace osmag::merge {

/// Bad pairs (file, line, what is wrong) or a degenerate set of them.
class AlignError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A point of B and the point of A it corresponds to, both in their map's local frame.
struct PointPair {
    model::LocalPoint b;
    model::LocalPoint a;
    int line = 0;  ///< in the CSV file, 0 when made in code
};

/// Limits of the pairs file, checked before anything large is allocated.
struct PairsLimits {
    std::size_t max_bytes = std::size_t{16} << 20;
    std::size_t max_pairs = 100000;
};

/// Parses a pairs CSV. The first line that is neither blank nor a `#` comment is the
/// header; it names the columns, in any order: `b_x,b_y,a_x,a_y` (metres in the maps'
/// local frames) or `b_lat,b_lon,a_lat,a_lon` (WGS84, taken into the frames); other
/// columns are ignored. Each later non-blank, non-comment line is one pair, with exactly
/// as many fields as the header, separated by commas (spaces around them allowed).
/// Throws AlignError "NAME:LINE: …" naming the problem (a missing column, a field that is
/// not a finite number, a latitude beyond ±90, a line with too few or too many fields, a
/// file over the limits). O(size of the text).
std::vector<PointPair> parse_pairs_csv(std::string_view text, const std::string& name, const model::LocalFrame& b_frame,
                                       const model::LocalFrame& a_frame, const PairsLimits& limits = {});
/// The same from a file. Throws AlignError when it cannot be read.
std::vector<PointPair> read_pairs_csv(const std::string& path, const model::LocalFrame& b_frame,
                                      const model::LocalFrame& a_frame, const PairsLimits& limits = {});

/// p ↦ scale · R(rotation) · p + (tx, ty); rotation counter-clockwise, radians.
struct Similarity {
    double rotation = 0.0;
    double scale = 1.0;
    double tx = 0.0;
    double ty = 0.0;
    model::LocalPoint apply(model::LocalPoint p) const noexcept;
};

struct AlignOptions {
    bool with_scale = false;    ///< a similarity (rotation, translation, scale); else rigid
    bool robust = false;        ///< RANSAC: pairs farther than inlier_threshold_m are rejected
    double inlier_threshold_m = 0.5;
    /// RANSAC tries every pair of pairs up to this many, else this many random ones
    /// (a fixed sequence: the same input gives the same result).
    std::size_t max_trials = 5000;
};

struct AlignResult {
    Similarity transform;
    std::vector<double> residuals;  ///< per pair: |T(b) − a| in metres
    std::vector<bool> inliers;      ///< all true without robust
    std::size_t inlier_count = 0;
    double rms = 0.0;               ///< over the inliers
};

/// The least-squares transform of B onto A. Preconditions none: throws AlignError for
/// fewer than 2 pairs, for B points that all coincide (no direction to fix the rotation),
/// for a similarity whose A points all coincide (scale 0), for a robust fit that finds
/// fewer than 2 inliers, for non-finite coordinates or any beyond 40,000 km of the origin,
/// and for a fit that is not finite. O(n) for the fit, O(min(n², t) ·
/// n) robust.
AlignResult estimate_alignment(const std::vector<PointPair>& pairs, const AlignOptions& options = {});

/// Moves every node of `b` (valid coordinates) through `transform`: from B's local frame
/// into A's, then back to WGS84. O(nodes).
void move_document(io::Document& b, const model::LocalFrame& b_frame, const model::LocalFrame& a_frame,
                   const Similarity& transform);

}  // namespace osmag::merge
