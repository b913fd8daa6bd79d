// gains_gen's command line against its --help: every option the help names is
// one the parser knows, and a mistyped one suggests it.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "cli_run.hpp"

namespace {

using pide_test::contains;
using pide_test::run_gains_gen;

/// Every "--name" in the text (a name: lower-case letters and '-', starting with a letter).
std::set<std::string> option_names(const std::string& text) {
    std::set<std::string> names;
    const auto name_char = [](char ch) { return (ch >= 'a' && ch <= 'z') || ch == '-'; };
    for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at + 2)) {
        std::size_t end = at + 2;
        if (end == text.size() || !(text[end] >= 'a' && text[end] <= 'z')) continue;
        while (end < text.size() && name_char(text[end])) ++end;
        names.insert(text.substr(at, end - at));
        at = end - 2;
    }
    return names;
}

}  // namespace

TEST_CASE("options: every option of --help is known to the parser, and a typo of it suggests it") {
    const pide_test::CliRun help = run_gains_gen({"--help"});
    REQUIRE(help.exit_code == 0);
    const std::set<std::string> names = option_names(help.out);
    for (const char* name : {"--config", "--out", "--csv", "--report", "--c-header", "--c-source", "--c-prefix",
                             "--repair", "--help", "--version"})
        CHECK(names.count(name) == 1);
    for (const std::string& name : names) {
        CAPTURE(name);
        const pide_test::CliRun alone = run_gains_gen({name});
        CHECK(!contains(alone.err, "unknown option"));
        const pide_test::CliRun typo = run_gains_gen({name + "x"});  // one edit from name, more from the others
        CHECK(typo.exit_code == 2);
        CHECK(contains(typo.err, "unknown option '" + name + "x' (did you mean '" + name + "'?)"));
    }
}

TEST_CASE("options: --help lists every option with a value under its value's name") {
    const std::string help = run_gains_gen({"-h"}).out;
    for (const char* line : {"\n  --config FILE    ", "\n  --out HEADER     ", "\n  --csv DIR        ",
                             "\n  --report FILE    ", "\n  --c-header FILE  ", "\n  --c-source FILE  ",
                             "\n  --c-prefix NAME  ", "\n  --repair         ", "\n  --version        "})
        CHECK_MESSAGE(contains(help, line), line);
}
