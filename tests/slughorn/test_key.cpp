#include <gtest/gtest.h>

#include <sstream>
#include <unordered_set>

#include <slughorn/key.hpp>

using slughorn::Key;
using slughorn::KeyIterator;

namespace {

// Takes a Key by value, as the API does, so implicit conversions are exercised.
Key accept(Key key) {
	return key;
}

} // namespace

TEST(Key, CodepointsAndNames) {
	const Key a(0x1F600);
	const Key b("logo-body");

	EXPECT_TRUE(a.isCodepoint());
	EXPECT_EQ(a.codepoint(), 0x1F600u);
	EXPECT_TRUE(b.isName());
	EXPECT_EQ(b.name(), "logo-body");
	EXPECT_EQ(a.type(), Key::Type::Codepoint);
	EXPECT_EQ(b.type(), Key::Type::Name);
}

TEST(Key, ImplicitConversions) {
	EXPECT_EQ(accept('A'), Key(65));
	EXPECT_EQ(accept(uint32_t{7}), Key(7));
	EXPECT_EQ(accept("x"), Key(std::string("x")));
	EXPECT_EQ(accept(std::string_view("y")), Key("y"));
	EXPECT_EQ(accept(0), Key(0u));
	EXPECT_EQ(Key(), Key(0));
}

TEST(Key, WrongKindAccessThrowsWithTheKey) {
	try {
		(void)Key("name").codepoint();
		FAIL();
	} catch(const std::logic_error& e) {
		EXPECT_NE(std::string(e.what()).find("'name' is a name"), std::string::npos) << e.what();
	}

	EXPECT_THROW((void)Key(65).name(), std::logic_error);
}

TEST(Key, OutOfRangeCodepointsAreRejected) {
	EXPECT_THROW(Key(-1), std::invalid_argument);
	EXPECT_THROW(Key(0x1'0000'0000LL), std::invalid_argument);
	EXPECT_NO_THROW(Key(0xFFFF'FFFFLL));
}

TEST(Key, OrderEqualityAndHash) {
	EXPECT_LT(Key(1), Key(2));
	EXPECT_LT(Key(0xFFFFFFFFu), Key("a")); // codepoints first
	EXPECT_LT(Key("a"), Key("b"));
	EXPECT_NE(Key(65), Key("65"));
	EXPECT_EQ(std::hash<Key>{}(Key("abc")), std::hash<Key>{}(Key(std::string("abc"))));

	std::unordered_set<Key> set{Key(65), Key("A"), Key(65)};

	EXPECT_EQ(set.size(), 2u);
}

TEST(Key, Printing) {
	std::ostringstream os;

	os << Key(0x41) << ' ' << Key(0x1F600) << ' ' << Key("hand");

	EXPECT_EQ(os.str(), "U+0041 U+1F600 hand");
}

TEST(KeyIterator, NamedSequence) {
	KeyIterator ki("widget");

	EXPECT_EQ(ki.peek(), Key("widget_0"));
	EXPECT_EQ(ki.next(), Key("widget_0"));
	EXPECT_EQ(ki.next(), Key("widget_1"));
	EXPECT_EQ(ki.count(), 2u);
	EXPECT_FALSE(ki.forced());
	EXPECT_TRUE(KeyIterator("brand", true).forced());
}

TEST(KeyIterator, NumberedSequence) {
	KeyIterator ki(0x1234);

	EXPECT_TRUE(ki.numbered());
	EXPECT_EQ(ki.next(), Key(0x1234));
	EXPECT_EQ(ki.next(), Key(0x1235));

	KeyIterator last(0xFFFFFFFFu);

	EXPECT_EQ(last.next(), Key(0xFFFFFFFFu));
	EXPECT_THROW(last.next(), std::overflow_error);
}
