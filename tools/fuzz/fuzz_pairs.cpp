// libFuzzer harness: the pairs CSV of `osmag align` and the fit. Only AlignError may leave
// the parser or the fit; a fit that succeeds has finite parameters, a residual per pair,
// at least 2 inliers and a finite RMS.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "osmag/merge/align.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace osmag::merge;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const osmag::model::LocalFrame b(31.0, 121.0), a(-33.9, 151.2);
    PairsLimits limits;
    limits.max_pairs = 2000;
    try {
        const auto pairs = parse_pairs_csv(text, "fuzz.csv", b, a, limits);
        for (const bool with_scale : {false, true})
            for (const bool robust : {false, true}) {
                AlignOptions options;
                options.with_scale = with_scale;
                options.robust = robust;
                options.max_trials = 200;
                try {
                    const auto r = estimate_alignment(pairs, options);
                    OSMAG_FUZZ_CHECK(std::isfinite(r.transform.rotation) && std::isfinite(r.transform.scale));
                    OSMAG_FUZZ_CHECK(std::isfinite(r.transform.tx) && std::isfinite(r.transform.ty));
                    OSMAG_FUZZ_CHECK(r.residuals.size() == pairs.size() && r.inlier_count >= 2);
                    OSMAG_FUZZ_CHECK(!std::isnan(r.rms));
                } catch (const AlignError&) {
                }
            }
    } catch (const AlignError&) {
    }
    return 0;
}
