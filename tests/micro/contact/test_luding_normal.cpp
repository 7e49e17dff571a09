#include <gtest/gtest.h>
#include "micro/contact/luding_normal.h"
TEST(LudingNormal, Placeholder) { SUCCEED(); }
