#include <gtest/gtest.h>
TEST(Mpc, Placeholder) {}
