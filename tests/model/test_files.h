// What the model tests share for files and refusals: a text file in GoogleTest's temporary
// directory, and the one-line message of a std::invalid_argument.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace heavelab::test {

// Writes `text` to <TempDir>/name and returns the path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

// The message of the std::invalid_argument that f() throws; `none` when it throws nothing.
template <class F>
std::string refusalOf(F&& f, const std::string& none = "") {
    try {
        std::forward<F>(f)();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return none;
}

}  // namespace heavelab::test
