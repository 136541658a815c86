#include <gtest/gtest.h>
#include "tsk.hpp"
