// estimate_alignment, the pairs CSV and move_document: a known transform plus noise comes
// back within the noise, wrong pairs are rejected with robust, degenerate sets and bad
// files are clear errors, and the generated campus moved and aligned back is where it was.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "generator/map_generator.hpp"
#include "osmag/merge/align.hpp"

using namespace osmag::merge;
using osmag::model::LocalFrame;
using osmag::model::LocalPoint;

namespace {

constexpr double pi = 3.14159265358979323846;

// Ten points of B spread over 40 m × 30 m, their images under `t`, with noise of up to
// `noise` metres from a fixed sequence.
std::vector<PointPair> pairs_under(const Similarity& t, double noise) {
    std::vector<PointPair> out;
    std::uint64_t state = 7;
    const auto jitter = [&]() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return (double(state >> 11) / double(1ULL << 53) * 2 - 1) * noise;
    };
    for (int k = 0; k < 10; ++k) {
        const LocalPoint b{4.0 * k - 18, 3.0 * ((k * 7) % 10) - 15};
        const LocalPoint image = t.apply(b);
        out.push_back({b, {image.x + jitter(), image.y + jitter()}, k + 2});
    }
    return out;
}

}  // namespace

TEST_CASE("a rigid transform plus noise comes back within the noise", "[merge][align]") {
    const Similarity truth{25.0 * pi / 180, 1.0, 12.0, -7.0};
    const auto result = estimate_alignment(pairs_under(truth, 0.01));
    CHECK(std::abs(result.transform.rotation - truth.rotation) < 1e-3);
    CHECK(result.transform.scale == 1.0);
    CHECK(std::abs(result.transform.tx - truth.tx) < 0.02);
    CHECK(std::abs(result.transform.ty - truth.ty) < 0.02);
    CHECK(result.rms < 0.015);
    CHECK(result.inlier_count == 10);
    // Without noise, exactly (to rounding).
    const auto exact = estimate_alignment(pairs_under(truth, 0.0));
    CHECK(exact.rms < 1e-9);
}

TEST_CASE("a similarity needs --scale, without it the fit stays rigid", "[merge][align]") {
    const Similarity truth{-40.0 * pi / 180, 1.05, -3.0, 8.0};
    AlignOptions options;
    options.with_scale = true;
    const auto scaled = estimate_alignment(pairs_under(truth, 0.0), options);
    CHECK(scaled.transform.scale == Approx(1.05).epsilon(1e-12));
    CHECK(std::abs(scaled.transform.rotation - truth.rotation) < 1e-12);
    CHECK(scaled.rms < 1e-9);
    const auto rigid = estimate_alignment(pairs_under(truth, 0.0));
    CHECK(rigid.transform.scale == 1.0);
    CHECK(rigid.rms > 0.3);  // a 5 % scale over 50 m cannot be fitted rigidly
}

TEST_CASE("wrong pairs are rejected with robust", "[merge][align]") {
    const Similarity truth{10.0 * pi / 180, 1.0, 100.0, 50.0};
    auto pairs = pairs_under(truth, 0.02);
    pairs[3].a.x += 5.0;  // two wrong correspondences
    pairs[7].a.y -= 8.0;
    const auto plain = estimate_alignment(pairs);
    CHECK(plain.rms > 1.0);
    AlignOptions options;
    options.robust = true;
    const auto robust = estimate_alignment(pairs, options);
    CHECK(robust.inlier_count == 8);
    CHECK_FALSE(robust.inliers[3]);
    CHECK_FALSE(robust.inliers[7]);
    CHECK(robust.rms < 0.03);
    CHECK(std::abs(robust.transform.rotation - truth.rotation) < 2e-3);
    CHECK(std::abs(robust.transform.tx - truth.tx) < 0.05);
    CHECK(robust.residuals[3] > 4.0);
}

TEST_CASE("degenerate pairs are clear errors", "[merge][align]") {
    CHECK_THROWS_WITH(estimate_alignment({{{0, 0}, {1, 1}}}), "need at least 2 pairs of points, not 1");
    CHECK_THROWS_WITH(estimate_alignment({{{2, 2}, {0, 0}}, {{2, 2}, {5, 5}}, {{2, 2}, {1, 0}}}),
                      "the points of B all coincide: a rotation needs two distinct points");
    AlignOptions scaled;
    scaled.with_scale = true;
    CHECK_THROWS_WITH(estimate_alignment({{{0, 0}, {3, 3}}, {{1, 0}, {3, 3}}}, scaled),
                      "the points of A all coincide: a scale needs two distinct points");
    // Found by fuzz_pairs: coordinates this large made the fit's sums of squares overflow
    // into a NaN rotation.
    for (const bool with_scale : {false, true}) {
        AlignOptions huge;
        huge.with_scale = with_scale;
        CHECK_THROWS_WITH(estimate_alignment({{{1e200, 0}, {0, 0}}, {{0, 1e200}, {1, 1}}, {{3, 4}, {5, 6}}}, huge),
                          Catch::Contains("more than 40,000 km from its map's origin"));
    }
    AlignOptions robust;
    robust.robust = true;
    robust.inlier_threshold_m = 0.1;
    // Three pairs that no transform makes agree two by two within 0.1 m.
    CHECK_THROWS_AS(estimate_alignment({{{0, 0}, {0, 0}}, {{1, 0}, {5, 0}}, {{0, 1}, {0, 9}}}, robust), AlignError);
}

TEST_CASE("the pairs CSV: header names the columns, errors name the line", "[merge][align]") {
    const LocalFrame b(31.0, 121.0), a(31.0, 121.0);
    const auto pairs = parse_pairs_csv("# from the survey\na_x, a_y ,b_x,b_y,note\n1,2,3,4,door\n\n5.5,6,7,8,x\n", "p.csv", b, a);
    REQUIRE(pairs.size() == 2);
    CHECK(pairs[0].b.x == 3.0);
    CHECK(pairs[0].a.y == 2.0);
    CHECK(pairs[1].a.x == 5.5);
    CHECK(pairs[1].line == 5);
    const auto geo = parse_pairs_csv("b_lat,b_lon,a_lat,a_lon\n31.0001,121,31,121.0001\n", "g.csv", b, a);
    REQUIRE(geo.size() == 1);
    CHECK(std::abs(geo[0].b.y - 11.09) < 0.05);  // 0.0001° of latitude
    CHECK(std::abs(geo[0].a.x - 9.54) < 0.05);   // 0.0001° of longitude at 31° N
    CHECK_THROWS_WITH(parse_pairs_csv("x,y\n1,2\n", "p.csv", b, a),
                      "p.csv:1: the header must name the columns b_x,b_y,a_x,a_y (metres) or b_lat,b_lon,a_lat,a_lon");
    CHECK_THROWS_WITH(parse_pairs_csv("b_x,b_y,a_x,a_y\n1,2,3\n", "p.csv", b, a), "p.csv:2: 3 fields, the header has 4");
    CHECK_THROWS_WITH(parse_pairs_csv("b_x,b_y,a_x,a_y\n1,2,3,nan\n", "p.csv", b, a),
                      "p.csv:2: 'nan' is not a finite number");
    CHECK_THROWS_WITH(parse_pairs_csv("b_lat,b_lon,a_lat,a_lon\n91,0,0,0\n", "p.csv", b, a),
                      "p.csv:2: latitude or longitude out of range");
    CHECK_THROWS_WITH(parse_pairs_csv("# nothing\n", "p.csv", b, a),
                      "p.csv: no header line (b_x,b_y,a_x,a_y or b_lat,b_lon,a_lat,a_lon)");
    PairsLimits limits;
    limits.max_pairs = 1;
    CHECK_THROWS_WITH(parse_pairs_csv("b_x,b_y,a_x,a_y\n1,2,3,4\n5,6,7,8\n", "p.csv", b, a, limits),
                      "p.csv:3: more than 1 pairs");
    CHECK_THROWS_AS(read_pairs_csv("/nonexistent/pairs.csv", b, a), AlignError);
}

TEST_CASE("the campus moved by a known transform and aligned back is where it was, to 1 mm", "[merge][align]") {
    const auto original = osmag::mapgen::generate_map({}).document;
    const osmag::io::Node& root = original.nodes.front();
    const LocalFrame frame(root.lat, root.lon);
    auto moved = original;
    const Similarity shift{33.0 * pi / 180, 1.0, 250.0, -120.0};
    move_document(moved, frame, frame, shift);
    // Pairs from four corners of the campus outline, as a surveyor would pick them.
    std::vector<PointPair> pairs;
    for (const std::size_t k : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}})
        pairs.push_back({frame.to_local(moved.nodes[k].lat, moved.nodes[k].lon),
                         frame.to_local(original.nodes[k].lat, original.nodes[k].lon), 0});
    const auto back = estimate_alignment(pairs);
    CHECK(back.rms < 1e-6);
    move_document(moved, frame, frame, back.transform);
    double worst = 0;
    for (std::size_t k = 0; k < original.nodes.size(); ++k) {
        const auto p = frame.to_local(original.nodes[k].lat, original.nodes[k].lon);
        const auto q = frame.to_local(moved.nodes[k].lat, moved.nodes[k].lon);
        worst = std::max(worst, std::hypot(p.x - q.x, p.y - q.y));
    }
    CHECK(worst < 1e-3);
}
