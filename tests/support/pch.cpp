// Builds the test programs' precompiled header (tests/support/pch.hpp); no code of its own.
