#include <catch2/catch.hpp>

#include "osmag/model/levels.hpp"

using osmag::model::level_to_string;
using osmag::model::LevelSet;
using osmag::model::parse_decimal;
using osmag::model::parse_height;

namespace {
std::vector<double> parsed(const char* text) {
    const auto set = LevelSet::parse(text);
    REQUIRE(set);
    return set->values();
}
}  // namespace

TEST_CASE("LevelSet::parse reads single levels", "[model][levels]") {
    CHECK(parsed("1") == std::vector<double>{1});
    CHECK(parsed("-1") == std::vector<double>{-1});
    CHECK(parsed("0.5") == std::vector<double>{0.5});
    CHECK(parsed("0") == std::vector<double>{0});
    CHECK(parsed(".5") == std::vector<double>{0.5});
    CHECK(parsed("+2") == std::vector<double>{2});
    CHECK(parsed("2.") == std::vector<double>{2});
    const auto minus_zero = parsed("-0");
    REQUIRE(minus_zero.size() == 1);
    CHECK_FALSE(std::signbit(minus_zero.front()));
}

TEST_CASE("LevelSet::parse reads lists, sorted and without duplicates", "[model][levels]") {
    CHECK(parsed("1;2") == std::vector<double>{1, 2});
    CHECK(parsed("2;1;2") == std::vector<double>{1, 2});
    CHECK(parsed(" 1 ; 2 ") == std::vector<double>{1, 2});
    CHECK(parsed("-1;0.5;3") == std::vector<double>{-1, 0.5, 3});
}

TEST_CASE("LevelSet::parse expands ranges", "[model][levels]") {
    CHECK(parsed("1-3") == std::vector<double>{1, 2, 3});
    CHECK(parsed("-2--1") == std::vector<double>{-2, -1});
    CHECK(parsed("-1-1") == std::vector<double>{-1, 0, 1});
    CHECK(parsed("0.5-2") == std::vector<double>{0.5, 1, 2});
    CHECK(parsed("-1.5--0.5") == std::vector<double>{-1.5, -1, -0.5});
    CHECK(parsed("1 - 3") == std::vector<double>{1, 2, 3});
    CHECK(parsed("2-2") == std::vector<double>{2});
    CHECK(parsed("0;2-3") == std::vector<double>{0, 2, 3});
    CHECK(parsed("1-1000").size() == 1000);
}

TEST_CASE("LevelSet::parse rejects what is not a level", "[model][levels]") {
    for (const char* bad : {"abc", "", " ", "1;;", "1;;2", "1;", ";1", "3-1", "nan", "NaN", "inf", "-inf", "1e3",
                            "1,2", "1-", "-", "--1", "1-2-3", "1 2", "0x10", "1-1001", "level 1", "1.2.3"}) {
        INFO("text: '" << bad << "'");
        CHECK_FALSE(LevelSet::parse(bad));
    }
}

TEST_CASE("LevelSet queries and canonical text", "[model][levels]") {
    const LevelSet a = *LevelSet::parse("1;2"), b = *LevelSet::parse("2-4"), c = *LevelSet::parse("-1;0.5");
    CHECK(a.contains(1));
    CHECK_FALSE(a.contains(1.5));
    CHECK(a.intersects(b));
    CHECK_FALSE(a.intersects(c));
    CHECK_FALSE(a.intersects(LevelSet{}));
    CHECK(a.lowest() == 1);
    CHECK(b.highest() == 4);
    CHECK(a.str() == "1;2");
    CHECK(b.str() == "2;3;4");
    CHECK(c.str() == "-1;0.5");
    CHECK(LevelSet{}.str().empty());
    CHECK(LevelSet({2, 1, 2}) == a);
    CHECK(level_to_string(1) == "1");
    CHECK(level_to_string(0.5) == "0.5");
    CHECK(level_to_string(-1) == "-1");
    CHECK(level_to_string(-0.0) == "0");
    CHECK(level_to_string(1000000) == "1000000");
    CHECK(level_to_string(0.1) == "0.1");
}

TEST_CASE("parse_decimal and parse_height", "[model][levels]") {
    CHECK(parse_decimal("3.2") == Approx(3.2));
    CHECK(*parse_decimal("3.2") == 3.2);
    CHECK_FALSE(parse_decimal(" 3"));
    CHECK_FALSE(parse_decimal("1e3"));
    CHECK_FALSE(parse_decimal("."));
    CHECK_FALSE(parse_decimal("-"));
    CHECK(*parse_height("3.2") == 3.2);
    CHECK(*parse_height(" 3.2 m ") == 3.2);
    CHECK(*parse_height("4m") == 4.0);
    CHECK_FALSE(parse_height("0"));
    CHECK_FALSE(parse_height("-3"));
    CHECK_FALSE(parse_height("tall"));
    CHECK_FALSE(parse_height("3 ft"));
    CHECK_FALSE(parse_height(""));
}
