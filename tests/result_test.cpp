// Result<T> (common/result.h): a value or an Error, and nothing else.
#include "result.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace orrery {
namespace {

Result<int> parse_digit(char c) {
    if (c < '0' || c > '9') return Error{std::string("'") + c + "' is not a digit", 3};
    return c - '0';
}

TEST(Result, HoldsTheValueOnSuccess) {
    const Result<int> r = parse_digit('7');
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(static_cast<bool>(r));
    EXPECT_EQ(r.value(), 7);
    EXPECT_EQ(*r, 7);
}

TEST(Result, HoldsTheErrorAndItsLineOnFailure) {
    const Result<int> r = parse_digit('x');
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().what, "'x' is not a digit");
    EXPECT_EQ(r.error().line, 3);
}

TEST(Result, MovesAMoveOnlyValueOut) {
    Result<std::unique_ptr<int>> r = std::make_unique<int>(5);
    ASSERT_TRUE(r.ok());
    std::unique_ptr<int> p = std::move(r).value();
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(*p, 5);
}

TEST(Result, AStringValueIsNotTakenForAnError) {
    const Result<std::string> r = std::string("text");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.value(), "text");
    EXPECT_EQ(r->size(), 4u);
}

TEST(Result, VoidIsOkUnlessGivenAnError) {
    const Result<void> fine;
    EXPECT_TRUE(fine.ok());
    const Result<void> bad = Error{"the file is empty"};
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().what, "the file is empty");
    EXPECT_EQ(bad.error().line, 0);
}

} // namespace
} // namespace orrery
