// TagList: the packed tags of an element. Invariants after every edit (order, keys and
// values as given, the block as small as packed), edits with views of the list itself,
// and the refusals of from_packed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "osmag/io/document.hpp"
#include "osmag/io/tag_list.hpp"

using osmag::io::Tag;
using osmag::io::TagList;
using osmag::io::TagView;

namespace {

// The list holds exactly `expected`, in order, through every way of reading it.
void check_holds(const TagList& list, const std::vector<Tag>& expected) {
    REQUIRE(list.size() == expected.size());
    CHECK(list.empty() == expected.empty());
    std::size_t characters = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CHECK(list[i].key == expected[i].key);
        CHECK(list[i].value == expected[i].value);
        CHECK(list.at(i) == TagView(expected[i]));
        characters += expected[i].key.size() + expected[i].value.size();
    }
    std::size_t k = 0;
    for (const TagView tag : list) CHECK(tag == TagView(expected[k++]));
    CHECK(k == expected.size());
    CHECK(static_cast<std::size_t>(list.end() - list.begin()) == expected.size());
    // Packed: a count, two ends per tag and the characters, nothing more.
    CHECK(list.packed().size() == (expected.empty() ? 0 : 4 + 8 * expected.size() + characters));
    CHECK(TagList::from_packed(list.packed()) == list);
}

}  // namespace

TEST_CASE("tag list: appends, reads and compares", "[io][tags]") {
    TagList list;
    check_holds(list, {});
    CHECK(list.packed().empty());  // a tagless element allocates nothing
    list.push_back({"osmAG:type", "area"});
    list.emplace_back("name", "");
    list.push_back(Tag{"", "empty key"});
    list.push_back({"name", "second name"});  // a file's duplicate keys are kept
    check_holds(list, {{"osmAG:type", "area"}, {"name", ""}, {"", "empty key"}, {"name", "second name"}});
    CHECK(list.front() == TagView{"osmAG:type", "area"});
    CHECK(list.back() == TagView{"name", "second name"});
    CHECK(list.find("name") == std::string_view(""));
    CHECK(list.position("name") == 1u);
    CHECK_FALSE(list.find("level"));
    CHECK_THROWS_AS(list.at(4), std::out_of_range);
    const TagList same{{"osmAG:type", "area"}, {"name", ""}, {"", "empty key"}, {"name", "second name"}};
    CHECK(same == list);
    CHECK(TagList{{"a", "bc"}} != TagList{{"ab", "c"}});  // where a key ends is part of the list
    CHECK(std::find(list.begin(), list.end(), TagView{"", "empty key"}).index() == 2);
    list.clear();
    check_holds(list, {});
}

TEST_CASE("tag list: set_value, erase and Element's set_tag, remove_tag", "[io][tags]") {
    TagList list{{"a", "1"}, {"b", "22"}, {"c", "333"}};
    list.set_value(1, "a much longer value than before");
    check_holds(list, {{"a", "1"}, {"b", "a much longer value than before"}, {"c", "333"}});
    list.set_value(1, "");
    list.erase(0);
    check_holds(list, {{"b", ""}, {"c", "333"}});
    list.erase(1);
    list.erase(0);
    check_holds(list, {});

    osmag::io::Way way;
    way.set_tag("level", "1");
    way.set_tag("name", "E1");
    way.set_tag("level", "2");
    check_holds(way.tags, {{"level", "2"}, {"name", "E1"}});
    CHECK(way.tag("name") == std::string_view("E1"));
    CHECK_FALSE(way.tag("height"));
    CHECK(way.remove_tag("level"));
    CHECK_FALSE(way.remove_tag("level"));
    check_holds(way.tags, {{"name", "E1"}});
}

TEST_CASE("tag list: edits with views of the list's own text", "[io][tags]") {
    TagList list{{"osmAG:from", "corridor 1"}, {"name", "x"}};
    // Appending a copy of a tag, and setting a value to another tag's: the views point
    // into the block that the edit moves.
    list.push_back(list[0]);
    list.set_value(1, list[0].value);
    list.emplace_back(list[1].value, list[2].key);
    check_holds(list, {{"osmAG:from", "corridor 1"},
                       {"name", "corridor 1"},
                       {"osmAG:from", "corridor 1"},
                       {"corridor 1", "osmAG:from"}});
    osmag::io::Way way;
    way.tags = list;
    way.set_tag("osmAG:to", *way.tag("osmAG:from"));
    CHECK(way.tags.back() == TagView{"osmAG:to", "corridor 1"});
}

TEST_CASE("tag list: random edits keep it equal to a vector of tags", "[io][tags]") {
    std::mt19937 random(11);
    TagList list;
    std::vector<Tag> model;
    const auto text = [&](std::size_t longest) {
        std::string s(std::uniform_int_distribution<std::size_t>(0, longest)(random), 'a');
        for (char& c : s) c = static_cast<char>('a' + random() % 26);
        return s;
    };
    for (int step = 0; step < 2000; ++step) {
        const auto action = random() % 4;
        if (action <= 1 || model.empty()) {
            Tag tag{text(12), text(40)};
            list.push_back(tag);
            model.push_back(tag);
        } else if (action == 2) {
            const std::size_t i = random() % model.size();
            model[i].value = text(30);
            list.set_value(i, model[i].value);
        } else {
            const std::size_t i = random() % model.size();
            model.erase(model.begin() + static_cast<std::ptrdiff_t>(i));
            list.erase(i);
        }
        if (step % 97 == 0) list.shrink_to_fit();
        if (step % 113 == 0) {  // edits go on from a view (a change copies its block first)
            const auto kept = std::make_shared<const std::string>(list.packed());
            const osmag::io::TagBlockViewer viewer(kept);
            list = viewer.view(*kept);
            CHECK(list.is_view() == !model.empty());
        }
        check_holds(list, model);
    }
}

TEST_CASE("tag list: from_packed refuses every block packed() cannot give", "[io][tags]") {
    const std::string good(TagList{{"k", "v"}, {"key", "value"}}.packed());
    CHECK(TagList::from_packed(good) == TagList{{"k", "v"}, {"key", "value"}});
    const auto refuses = [](std::string bytes, const char* why) {
        INFO(why);
        CHECK_THROWS_AS(TagList::from_packed(bytes), std::invalid_argument);
        const osmag::io::TagBlockViewer viewer(std::make_shared<int>(0));
        CHECK_THROWS_AS(viewer.view(bytes), std::invalid_argument);
    };
    refuses(std::string("\x01\x00", 2), "shorter than its count");
    refuses(std::string(4, '\0'), "an empty list as a block");
    refuses(good.substr(0, 12), "more ends than the block holds");
    refuses(good + "x", "characters after the last value");
    refuses(good.substr(0, good.size() - 1), "an end past the text");
    std::string unordered = good;
    std::swap(unordered[4], unordered[8]);  // the first key's end after its value's
    refuses(unordered, "ends out of order");
    std::string huge = good;
    huge[3] = '\x7f';  // a count of two billion
    refuses(huge, "a count the block cannot hold");
}

TEST_CASE("tag list: a view of a kept block, its copies and changes, and the owner's lifetime", "[io][tags]") {
    const std::vector<Tag> tags{{"osmAG:type", "area"}, {"name", "room 1"}};
    bool freed = false;
    const auto* bytes = new std::string(TagList{{"osmAG:type", "area"}, {"name", "room 1"}}.packed());
    std::shared_ptr<const void> owner(bytes, [&freed](const std::string* b) {
        freed = true;
        delete b;
    });
    TagList view;
    {
        const osmag::io::TagBlockViewer viewer(std::move(owner));
        view = viewer.view(*bytes);
        CHECK(viewer.view("").empty());
        CHECK_FALSE(viewer.view("").is_view());
    }
    // The list keeps the owner after the viewer, and reads the block where it is.
    CHECK_FALSE(freed);
    CHECK(view.is_view());
    CHECK(view.packed().data() == bytes->data());
    check_holds(view, tags);
    TagList copy = view;  // shares the block
    CHECK(copy.is_view());
    CHECK(copy.packed().data() == bytes->data());
    TagList moved = std::move(copy);
    CHECK(moved.packed().data() == bytes->data());
    CHECK(copy.empty());  // NOLINT(bugprone-use-after-move): a moved-from list is empty
    moved.set_value(1, "room 2");  // a change copies first
    CHECK_FALSE(moved.is_view());
    check_holds(moved, {{"osmAG:type", "area"}, {"name", "room 2"}});
    check_holds(view, tags);
    TagList appended = view;
    appended.push_back({"level", "1"});
    CHECK_FALSE(appended.is_view());
    check_holds(appended, {{"osmAG:type", "area"}, {"name", "room 1"}, {"level", "1"}});
    TagList shrunk = view;
    shrunk.shrink_to_fit();  // nothing to give back: still the view
    CHECK(shrunk.is_view());
    shrunk.clear();
    CHECK(shrunk.empty());
    CHECK_FALSE(shrunk.is_view());
    CHECK_FALSE(freed);
    view = TagList{};  // the last view gone: the owner goes with it
    CHECK(freed);
    check_holds(appended, {{"osmAG:type", "area"}, {"name", "room 1"}, {"level", "1"}});
}
