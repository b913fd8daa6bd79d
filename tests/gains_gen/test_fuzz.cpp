// A deterministic mutation run of gains_gen: the configuration, expression
// and table parsers on their own, and the whole command in-process
// (pide::gains_cli::run), on mutants of the repository's configurations and
// table files. Asserted for every mutant:
//   - nothing escapes but the parser's own error type (the command: no
//     exception at all; the sanitizer preset adds memory and UB checks),
//   - the exit code is 0, 2 or 3, and a message is one line of bounded size,
//   - a failed run leaves no file, a successful one exactly its outputs,
//   - no input file (the configuration, the tables) is changed.
// A few accepted headers are kept for gains_gen_fuzz_compile, which compiles
// them with the host compiler. A histogram of exit codes is printed.
//
// Solves are kept cheap: a mutant that parses and would need a large grid
// (cost (1/6 + D1/2) N^3, docs/numerics.md) gets its grid or max_grid line
// lowered (or a max_grid line added), and max_table_bytes is capped, before
// the command runs; mutants too costly even at the smallest grid only parse.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/expression.hpp"
#include "pide/gains/table_file.hpp"

namespace {

namespace fs = std::filesystem;
using pide_test::read_bytes;
using pide_test::write_bytes;

constexpr std::uint64_t kSeed = 0x5eed'9a17'0bad'cafeULL;
constexpr std::size_t kCommandRuns = 2400;
constexpr std::size_t kParserRuns = 6000;  // each of the configuration, expression and table parsers
constexpr std::size_t kKeptHeaders = 4;
constexpr double kSolveBudget = 2.0e6;  // (1/6 + D1/2) N^3 at the largest grid a mutant may use
constexpr std::size_t kTableBytesCap = 65536;
constexpr std::size_t kLongestMessage = 2000;

/// splitmix64: the same sequence on every platform (std distributions are not).
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
    bool chance(unsigned percent) { return below(100) < percent; }
    template <class T>
    const T& pick(const std::vector<T>& items) {
        return items[below(items.size())];
    }

private:
    std::uint64_t state_;
};

const std::vector<std::string> kTokens = {"0",
                                          "1",
                                          "-1",
                                          "4",
                                          "8",
                                          "1e308",
                                          "-1e308",
                                          "1e-320",
                                          "4e-46",
                                          "1e39",
                                          "nan",
                                          "inf",
                                          "-0",
                                          "+",
                                          "0x10",
                                          "1e",
                                          ".",
                                          "..",
                                          "::",
                                          "_",
                                          "__",
                                          "=",
                                          "==",
                                          ",",
                                          ",,",
                                          "#",
                                          "(",
                                          ")",
                                          "((",
                                          "^",
                                          "*",
                                          "/",
                                          "x",
                                          "y",
                                          "pi",
                                          "e",
                                          "sqrt(",
                                          "exp(",
                                          "log(",
                                          "pow(",
                                          "min(",
                                          "max(",
                                          "1/(x-0.5)",
                                          "\xEF\xBB\xBF",
                                          "\xE2\x88\x92",
                                          "\xFF",
                                          "\xC3\xA9",
                                          "\t",
                                          "\r",
                                          "\n",
                                          " ",
                                          "std",
                                          "pide",
                                          "while",
                                          "NULL",
                                          "linux",
                                          "size_t",
                                          "a::b",
                                          "c_table.csv",
                                          "f_table.csv",
                                          "J1.csv",
                                          "/dev/null",
                                          "..",
                                          "auto",
                                          "off",
                                          "on",
                                          "double",
                                          "float",
                                          "trapezoid",
                                          "simpson",
                                          "true",
                                          "false",
                                          "99999999999999999999999",
                                          std::string(300, '9'),
                                          std::string(100, 'x')};

const std::vector<std::string> kLines = {"grid = 4",
                                         "grid = 5",
                                         "grid = 7",
                                         "grid = 8",
                                         "grid = 3",
                                         "max_grid = 8",
                                         "max_grid = 7",
                                         "tolerance = 1e-13",
                                         "tolerance = 0.5",
                                         "scalar = double",
                                         "scalar = float",
                                         "namespace = a::b",
                                         "namespace = while",
                                         "namespace = NULL",
                                         "namespace = x::std",
                                         "namespace = pide",
                                         "saturation = -1, 1",
                                         "saturation = -4e-46, 4e-46",
                                         "saturation = -1e39, 1e39",
                                         "saturation = 0, 0",
                                         "output_filter_tau = 1e40",
                                         "output_filter_tau = 0.5",
                                         "reconstruction = off",
                                         "source_correction = off",
                                         "quadrature = trapezoid",
                                         "allow_discontinuous_kernels = true",
                                         "max_table_bytes = 1",
                                         "max_table_bytes = 200",
                                         "c_table = c_table.csv",
                                         "f_table = f_table.csv",
                                         "c_table = /dev/null",
                                         "c_table = .",
                                         "f = 0",
                                         "c = 0",
                                         "c = x",
                                         "f = 1/(x - y)",
                                         "D1 = 1e-13",
                                         "D2 = 0.37",
                                         "period = 1e-9",
                                         "sensors = 3",
                                         "sensors = 100001",
                                         "\xEF\xBB\xBF"
                                         "c = 0",
                                         "key without value",
                                         "= 1",
                                         "c =",
                                         "#",
                                         ""};

struct Seed {
    std::string name;
    std::string text;
};

std::vector<Seed> read_seeds(const std::vector<fs::path>& directories, const std::set<std::string>& extensions) {
    std::vector<Seed> seeds;
    for (const fs::path& directory : directories)
        for (const auto& entry : fs::directory_iterator(directory))
            if (entry.is_regular_file() && extensions.count(entry.path().extension().string()) != 0)
                seeds.push_back({entry.path().filename().string(), read_bytes(entry.path())});
    std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.name < b.name; });
    return seeds;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

/// One to four mutations of text (one in half the mutants): bytes, tokens,
/// lines, splices from other seeds.
std::string mutate(std::string text, Random& random, const std::vector<Seed>& seeds) {
    const std::size_t count = random.chance(50) ? 1 : 2 + random.below(3);
    for (std::size_t m = 0; m < count; ++m) {
        const std::size_t at = random.below(text.size() + 1);
        switch (random.below(9)) {
        case 0:  // flip a bit
            if (!text.empty()) text[random.below(text.size())] ^= static_cast<char>(1u << random.below(8));
            break;
        case 1:  // a random byte
            if (!text.empty()) text[random.below(text.size())] = static_cast<char>(random.below(256));
            break;
        case 2:  // insert a token
            text.insert(at, random.pick(kTokens));
            break;
        case 3:  // delete a range
            if (!text.empty()) text.erase(random.below(text.size()), 1 + random.below(12));
            break;
        case 4: {  // replace a line's value
            std::vector<std::string> lines = lines_of(text);
            if (lines.empty()) break;
            std::string& line = lines[random.below(lines.size())];
            const std::size_t equals = line.find('=');
            if (equals != std::string::npos) line = line.substr(0, equals + 1) + " " + random.pick(kTokens);
            text = joined(lines);
            break;
        }
        case 5: {  // insert, duplicate or delete a line
            std::vector<std::string> lines = lines_of(text);
            const std::size_t where = random.below(lines.size() + 1);
            const unsigned what = static_cast<unsigned>(random.below(3));
            if (what == 0) lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(where), random.pick(kLines));
            if (what == 1 && where < lines.size())
                lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(where), lines[where]);
            if (what == 2 && where < lines.size()) lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(where));
            text = joined(lines);
            break;
        }
        case 6: {  // a line of another seed
            const std::vector<std::string> other = lines_of(random.pick(seeds).text);
            if (other.empty()) break;
            std::vector<std::string> lines = lines_of(text);
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(random.below(lines.size() + 1)),
                         other[random.below(other.size())]);
            text = joined(lines);
            break;
        }
        case 7:  // truncate
            text.resize(random.below(text.size() + 1));
            break;
        default: {  // a digit changed (numbers are most of a configuration)
            std::vector<std::size_t> digits;
            for (std::size_t i = 0; i < text.size(); ++i)
                if (text[i] >= '0' && text[i] <= '9') digits.push_back(i);
            if (!digits.empty()) text[random.pick(digits)] = static_cast<char>('0' + random.below(10));
            break;
        }
        }
    }
    return text;
}

/// The line `number` (from 1) of text replaced by `line`.
std::string with_line(const std::string& text, std::size_t number, const std::string& line) {
    std::vector<std::string> lines = lines_of(text);
    if (number >= 1 && number <= lines.size()) lines[number - 1] = line;
    return joined(lines);
}

/// The mutant made cheap to solve (see the file comment), or nothing when even
/// the smallest grid is too costly. Only a mutant that parses is changed.
std::optional<std::string> cheap(const std::string& text, const fs::path& config_path) {
    pide::gains::Config config;
    try {
        config = pide::gains::parse_config(text, config_path.string());
    } catch (const pide::gains::ConfigError&) {
        return text;  // the command refuses it before any solve
    }
    const auto cost = [&config](std::size_t n) {
        return (1.0 / 6.0 + config.input_delay_s / 2.0) * std::pow(static_cast<double>(n), 3.0);
    };
    std::size_t affordable = 4;
    while (cost(affordable + 1) <= kSolveBudget && affordable < 10240) ++affordable;
    std::string result = text;
    if (cost(config.grid ? 4 : 8) > kSolveBudget) return std::nullopt;
    if (config.grid && *config.grid > affordable)
        result = with_line(result, config.key_sites.at("grid").line, "grid = " + std::to_string(affordable));
    if (!config.grid && config.max_grid > affordable) {
        const std::string line = "max_grid = " + std::to_string(std::max<std::size_t>(affordable, 8));
        if (const auto site = config.key_sites.find("max_grid"); site != config.key_sites.end())
            result = with_line(result, site->second.line, line);
        else
            result = joined(lines_of(result)) + line + "\n";
    }
    if (config.max_table_bytes > kTableBytesCap) {
        const std::string line = "max_table_bytes = " + std::to_string(kTableBytesCap);
        if (const auto site = config.key_sites.find("max_table_bytes"); site != config.key_sites.end())
            result = with_line(result, site->second.line, line);
        else
            result = joined(lines_of(result)) + line + "\n";
    }
    return result;
}

std::set<std::string> files_under(const fs::path& directory) {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(directory))
        if (!entry.is_directory()) names.insert(entry.path().lexically_relative(directory).string());
    return names;
}

struct Tally {
    std::map<int, std::size_t> exits;
    std::size_t parse_only = 0, lowered = 0, kept = 0;
    double slowest_ms = 0.0;
    std::map<std::string, std::size_t> first_words;  ///< reason_of() of each message
};

/// A message without its prefix, file, line, key and value: "gains_gen: error: FILE:3: key 'k':
/// value 'v': what" -> the start of "what" (for a histogram of the reasons).
std::string reason_of(const std::string& message) {
    const std::string line = message.substr(0, message.find('\n'));
    std::size_t start = line.find("': value '");
    if (start != std::string::npos) {
        const std::size_t end = line.find("': ", start + 10);
        start = end == std::string::npos ? std::string::npos : end + 3;
    }
    if (start == std::string::npos) {
        const std::size_t colon = line.rfind(": ", 120);
        start = colon == std::string::npos ? 0 : colon + 2;
    }
    return line.substr(start, 48);
}

}  // namespace

TEST_CASE("fuzz: the configuration, expression and table parsers throw only their own errors") {
    const std::string data = PIDE_FUZZ_TEST_DATA_DIR;
    const std::vector<Seed> configs =
        read_seeds({PIDE_FUZZ_TEST_DATA_DIR, PIDE_FUZZ_PAPER_CONFIG_DIR}, {".conf", ".csv"});
    const std::vector<Seed> tables = read_seeds({PIDE_FUZZ_TEST_DATA_DIR}, {".csv"});
    REQUIRE(configs.size() >= 10);
    std::vector<Seed> expressions;
    for (const Seed& seed : configs)
        for (const std::string& line : lines_of(seed.text))
            if (line.rfind("c = ", 0) == 0 || line.rfind("f = ", 0) == 0)
                expressions.push_back({seed.name, line.substr(4)});
    for (const char* text : {"sin(pi * x) * exp(-y)", "pow(x, y) + min(x, max(y, 0.5))", "-x^2^-y",
                             "tanh(1e3 * (x - y))", "log(abs(x - 0.5) + 1e-300)", "sqrt(x) / (1 + y)"})
        expressions.push_back({"built-in", text});
    Random random(kSeed);
    std::size_t accepted[3] = {0, 0, 0};
    const double points[] = {0.0, 1e-9, 0.25, 0.5, 1.0 - 1e-12, 1.0};
    for (std::size_t run = 0; run < kParserRuns; ++run) {
        const std::string config = mutate(random.pick(configs).text, random, configs);
        try {
            (void)pide::gains::parse_config(config, data + "/fuzz.conf");
            ++accepted[0];
        } catch (const pide::gains::ConfigError&) {}
        const std::string expression = mutate(random.pick(expressions).text, random, configs);
        try {
            const auto compiled = pide::gains::Expression::compile(expression, pide::gains::Variables::x_and_y);
            for (const double x : points)
                for (const double y : points) (void)compiled(x, y);
            ++accepted[1];
        } catch (const pide::gains::ExpressionError& error) {
            CHECK(error.column() >= 1);
            CHECK(error.column() <= expression.size() + 1);
        }
        const std::string table = mutate(random.pick(tables).text, random, tables);
        try {
            const auto c = pide::gains::parse_c_table(table, "fuzz.csv");
            for (const double x : points) (void)c(x);
            ++accepted[2];
        } catch (const pide::gains::TableError&) {}
        try {
            const auto f = pide::gains::parse_f_table(table, "fuzz.csv");
            for (const double x : points)
                for (const double y : points) (void)f(x, y);
        } catch (const pide::gains::TableError&) {}
    }
    std::cout << "fuzz: parsers: " << kParserRuns << " mutants each; accepted: configuration " << accepted[0]
              << ", expression " << accepted[1] << ", c table " << accepted[2] << "\n";
}

TEST_CASE("fuzz: the whole command on mutated configurations and tables") {
    const fs::path work = fs::path(PIDE_FUZZ_WORK_DIR);
    const fs::path kept_dir = work / "headers";
    const fs::path run_dir = work / "run";
    fs::remove_all(work);
    fs::create_directories(kept_dir);
    const std::vector<Seed> configs =
        read_seeds({PIDE_FUZZ_TEST_DATA_DIR, PIDE_FUZZ_PAPER_CONFIG_DIR}, {".conf", ".csv"});
    const std::vector<Seed> tables = read_seeds({PIDE_FUZZ_TEST_DATA_DIR}, {".csv"});
    REQUIRE(configs.size() >= 10);
    Random random(kSeed ^ 0xc11ULL);
    Tally tally;
    std::size_t crashes = 0;
    std::ofstream messages(work / "messages.txt", std::ios::binary);  // every error message, for reading
    for (std::size_t run = 0; run < kCommandRuns; ++run) {
        fs::remove_all(run_dir);
        fs::create_directories(run_dir);
        const fs::path config = run_dir / "plant.conf";
        // The inputs: the configuration and every table file (mutated now and then).
        std::map<std::string, std::string> inputs;
        for (const Seed& table : tables)
            inputs[table.name] = random.chance(10) ? mutate(table.text, random, tables) : table.text;
        std::string text = mutate(random.pick(configs).text, random, configs);
        const std::optional<std::string> affordable = cheap(text, config);
        if (!affordable) {
            ++tally.parse_only;
            continue;
        }
        if (*affordable != text) ++tally.lowered;
        text = *affordable;
        inputs["plant.conf"] = text;
        for (const auto& [name, bytes] : inputs) write_bytes(run_dir / name, bytes);

        const fs::path out = run_dir / "out";
        std::vector<std::string> arguments{"--config", config.string(),
                                           "--out",    (out / "gains.hpp").string(),
                                           "--report", (out / "report.json").string(),
                                           "--csv",    (out / "csv").string()};
        switch (random.below(40)) {  // now and then a command line that is wrong or aims at an input
        case 0: arguments[3] = config.string(); break;
        case 1: arguments[5] = (run_dir / "c_table.csv").string(); break;
        case 2: arguments[3] = (run_dir / "f_table.csv").string(); break;
        case 3: arguments.resize(2); break;
        case 4: arguments.push_back("--out"); break;
        case 5: arguments.push_back("--frobnicate"); break;
        case 6:
            arguments[7] = (out / "csv" / ".." / "csv").string();
            arguments[5] = (out / "csv" / "K.csv").string();
            break;
        default: break;
        }
        // A table file the command line names as an output is an input only when the
        // configuration names it (the guard refuses it then); otherwise the command may
        // replace or, on failure, remove it like any output.
        std::set<std::string> inputs_named{"plant.conf"};
        for (const fs::path& table : pide::gains::named_table_files(text, config.string()))
            inputs_named.insert(table.lexically_relative(run_dir).lexically_normal().string());
        for (std::size_t i = 1; i < arguments.size(); i += 2) {
            const std::string name = fs::path(arguments[i]).lexically_relative(run_dir).string();
            if (arguments[i - 1] != "--config" && inputs.count(name) != 0 && inputs_named.count(name) == 0)
                inputs.erase(name);
        }
        const std::set<std::string> before = files_under(run_dir);
        std::ostringstream out_stream, err_stream;
        int exit_code = -1;
        const auto start = std::chrono::steady_clock::now();
        try {
            exit_code = pide::gains_cli::run(arguments, out_stream, err_stream);
        } catch (const std::exception& error) {
            ++crashes;
            FAIL_CHECK("run " << run << ": an exception escaped the command: " << error.what() << "\nconfiguration:\n"
                              << text);
            continue;
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        tally.slowest_ms = std::max(tally.slowest_ms, ms);
        ++tally.exits[exit_code];
        const std::string err = err_stream.str();
        CAPTURE(run);
        CAPTURE(text);
        CAPTURE(err);
        CHECK((exit_code == 0 || exit_code == 2 || exit_code == 3));
        // The inputs are unchanged (a wrong command line may still have outputs on them).
        for (const auto& [name, bytes] : inputs) {
            CAPTURE(name);
            CHECK(fs::is_regular_file(run_dir / name));
            CHECK(read_bytes(run_dir / name) == bytes);
        }
        const std::set<std::string> after = files_under(run_dir);
        if (exit_code == 0) {
            CHECK(err.empty());
            const pide::gains::Config parsed = pide::gains::parse_config(text, config.string());
            const bool outlet = parsed.feedback == pide::Feedback::outlet;
            std::set<std::string> expected = before;
            for (std::size_t i = 1; i < arguments.size(); i += 2) {
                const fs::path value(arguments[i]);
                if (arguments[i - 1] == "--out" || arguments[i - 1] == "--report")
                    expected.insert(value.lexically_relative(run_dir).lexically_normal().string());
                if (arguments[i - 1] == "--csv")
                    for (const char* name :
                         outlet ? std::vector<const char*>{"K.csv", "J.csv", "P1.csv", "P.csv", "KY.csv", "KU.csv"}
                                : std::vector<const char*>{"J1.csv", "G1.csv", "J0.csv", "K.csv", "J.csv"})
                        expected.insert((value / name).lexically_relative(run_dir).lexically_normal().string());
            }
            CHECK(after == expected);
            const bool keep = tally.kept < kKeptHeaders && (run % 7 == 0 || tally.kept == 0);
            if (keep) {
                const std::string name = "sample_" + std::to_string(tally.kept);
                const std::string controller = outlet ? "OutletController" : "Controller";
                fs::copy_file(out / "gains.hpp", kept_dir / (name + ".hpp"));
                write_bytes(kept_dir / (name + ".cpp"),
                            "#include <cerrno>\n#include <cstdint>\n#include <climits>\n#include <cstddef>\n"
                            "#include \"" +
                                name +
                                ".hpp\"\n#include \"pide/controller.hpp\"\n#include \"pide/outlet_controller.hpp\"\n"
                                "extern ::pide::" +
                                controller + "<::" + parsed.name_space + "::Gains> " + name +
                                "_controller;\n"
                                "::pide::" +
                                controller + "<::" + parsed.name_space + "::Gains> " + name + "_controller;\n");
                write_bytes(kept_dir / (name + ".conf"), text);
                ++tally.kept;
            }
        } else {
            std::set<std::string> kept_inputs;  // before, less the outputs on files that were no input
            for (const std::string& name : before)
                if (inputs.count(name) != 0) kept_inputs.insert(name);
            CHECK(after == kept_inputs);  // no output, no temporary
            CHECK(err.rfind("gains_gen: error: ", 0) == 0);
            const std::string first_line = err.substr(0, err.find('\n'));
            CHECK(first_line.size() <= kLongestMessage);
            CHECK(err.size() <= kLongestMessage + 1000);  // the usage text follows a usage error
            ++tally.first_words[reason_of(err)];
            messages << first_line << '\n';
        }
    }
    std::cout << "fuzz: command: " << kCommandRuns << " mutants, " << tally.parse_only
              << " too costly to solve (parsed only), " << tally.lowered << " with a lowered grid or budget\n";
    for (const auto& [code, count] : tally.exits) std::cout << "fuzz: exit " << code << ": " << count << "\n";
    std::cout << "fuzz: crashes (exceptions escaping the command): " << crashes << "\n";
    std::cout << "fuzz: slowest run " << tally.slowest_ms << " ms\n";
    std::cout << "fuzz: kept " << tally.kept << " headers in " << kept_dir.string() << "\n";
    std::vector<std::pair<std::size_t, std::string>> reasons;
    for (const auto& [words, count] : tally.first_words) reasons.emplace_back(count, words);
    std::sort(reasons.rbegin(), reasons.rend());
    for (std::size_t i = 0; i < reasons.size() && i < 25; ++i)
        std::cout << "fuzz: reason " << reasons[i].first << " x " << reasons[i].second << "\n";
    CHECK(crashes == 0);
    CHECK(tally.exits[0] > 0);
    CHECK(tally.exits[2] > 0);
    CHECK(tally.kept >= 1);
    fs::remove_all(run_dir);
}
