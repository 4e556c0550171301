// The precompiled header of the test programs (MOORSIM_TEST_PCH): the headers nearly every test
// includes, parsed once per build instead of once per test program (about 4 s each here). It is
// forced into every test, so a test still includes what it uses, as if this file did not exist.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "moorsim/driver.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"
