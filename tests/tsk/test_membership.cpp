#include <gtest/gtest.h>
#include "tsk.hpp"
TEST(Membership, TriangleApex) { EXPECT_EQ(tsk::membership(tsk::triangle(-1.0, 0.0, 1.0), 0.0), 1.0); }
