#include "pide/host_sim/fault_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

#include "pide/host_sim/options.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::host_sim {

namespace {

using pide::plot::compact_number;

struct KindRule {
    FaultItemKind kind;
    std::string_view word;
    std::initializer_list<std::string_view> required;
    std::initializer_list<std::string_view> optional;
};

const KindRule kKinds[] = {
    {FaultItemKind::nan, "nan", {"sensors", "t", "steps"}, {}},
    {FaultItemKind::stuck, "stuck", {"sensors", "t"}, {"value", "duration"}},
    {FaultItemKind::dropout, "dropout", {"t", "duration"}, {}},
    {FaultItemKind::spike, "spike", {"sensors", "t", "value"}, {}},
};

std::string_view trim(std::string_view text) {
    const auto space = [](char c) { return c == ' ' || c == '\t'; };
    while (!text.empty() && space(text.front())) text.remove_prefix(1);
    while (!text.empty() && space(text.back())) text.remove_suffix(1);
    return text;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t begin = 0;
    while (true) {
        const auto at = text.find(separator, begin);
        parts.push_back(text.substr(begin, at == std::string_view::npos ? std::string_view::npos : at - begin));
        if (at == std::string_view::npos) return parts;
        begin = at + 1;
    }
}

std::string joined(std::initializer_list<std::string_view> words, std::string_view last_separator) {
    std::string text;
    std::size_t n = 0;
    for (std::string_view word : words) {
        text += n == 0 ? std::string_view() : n + 1 == words.size() ? last_separator : std::string_view(", ");
        text += word;
        ++n;
    }
    return text;
}

class ItemParser {
public:
    ItemParser(std::size_t position, std::string_view text) : position_(position), text_(text) {}

    [[noreturn]] void fail(const std::string& why) const {
        throw UsageError("option --faults: item " + std::to_string(position_) + " '" + echoed(text_) + "': " + why);
    }

    double number(std::string_view key, std::string_view value) const {
        double x = 0.0;
        const char* end = value.data() + value.size();
        const auto [ptr, ec] = std::from_chars(value.data(), end, x);
        if (value.empty() || ec != std::errc{} || ptr != end || !std::isfinite(x))
            fail(std::string(key) + " = '" + echoed(value) + "': not a finite number");
        return x;
    }

    std::uint64_t count(std::string_view key, std::string_view value) const {
        std::uint64_t n = 0;
        const char* end = value.data() + value.size();
        const auto [ptr, ec] = std::from_chars(value.data(), end, n);
        if (value.empty() || ec != std::errc{} || ptr != end)
            fail(std::string(key) + " = '" + echoed(value) + "': not a non-negative integer");
        return n;
    }

    std::vector<SensorRange> sensors(std::string_view key, std::string_view value) const {
        std::vector<SensorRange> ranges;
        for (std::string_view part : split(value, '+')) {
            part = trim(part);
            if (part == "outlet") {
                ranges.push_back({0, 0, true});
                continue;
            }
            const auto dash = part.find('-');
            const std::string_view a = trim(part.substr(0, dash));
            const std::string_view b = dash == std::string_view::npos ? a : trim(part.substr(dash + 1));
            if (a.empty() || b.empty())
                fail(std::string(key) + " = '" + echoed(value) +
                     "': expected indices, A-B ranges or outlet joined by +");
            const std::uint64_t first = count(key, a), last = count(key, b);
            if (last < first) fail(std::string(key) + ": range '" + echoed(part) + "' runs backwards");
            ranges.push_back({static_cast<std::size_t>(first), static_cast<std::size_t>(last), false});
        }
        return ranges;
    }

    FaultItem parse() const {
        FaultItem item;
        item.text = std::string(text_);
        const auto colon = text_.find(':');
        const std::string_view word = trim(text_.substr(0, colon));
        const KindRule* rule = nullptr;
        for (const KindRule& candidate : kKinds)
            if (candidate.word == word) rule = &candidate;
        if (rule == nullptr) fail("unknown kind '" + echoed(word) + "' (expected nan, stuck, dropout or spike)");
        item.kind = rule->kind;
        const auto takes = [rule](std::string_view key) {
            return std::find(rule->required.begin(), rule->required.end(), key) != rule->required.end() ||
                   std::find(rule->optional.begin(), rule->optional.end(), key) != rule->optional.end();
        };
        const std::string keys =
            joined(rule->required, rule->optional.size() == 0 ? " and " : ", ") +
            (rule->optional.size() == 0 ? "" : ", and optionally " + joined(rule->optional, " or "));
        std::vector<std::string_view> given;
        if (colon == std::string_view::npos || trim(text_.substr(colon + 1)).empty())
            fail(std::string(rule->word) + " needs " + keys);
        for (std::string_view pair : split(text_.substr(colon + 1), ',')) {
            const auto eq = pair.find('=');
            if (eq == std::string_view::npos) fail("'" + echoed(trim(pair)) + "' is not key=value");
            std::string_view key = trim(pair.substr(0, eq));
            const std::string_view value = trim(pair.substr(eq + 1));
            if (key == "sensor") key = "sensors";
            if (!takes(key)) fail(std::string(rule->word) + " takes " + keys + ", not '" + echoed(key) + "'");
            if (std::find(given.begin(), given.end(), key) != given.end())
                fail("key '" + std::string(key) + "' given twice");
            given.push_back(key);
            if (key == "sensors") {
                item.sensors = sensors(key, value);
            } else if (key == "t") {
                item.t_s = number(key, value);
                if (item.t_s < 0.0 || item.t_s > kMaxTEnd)
                    fail("t = " + compact_number(item.t_s, 9) + ": must be >= 0 and at most " +
                         compact_number(kMaxTEnd));
            } else if (key == "steps") {
                const std::uint64_t steps = count(key, value);
                if (steps < 1 || steps > 1'000'000'000) fail("steps = " + std::string(value) + ": must be 1 to 1e9");
                item.steps = static_cast<std::size_t>(steps);
            } else if (key == "duration") {
                item.duration_s = number(key, value);
                if (!(*item.duration_s > 0.0))
                    fail("duration = " + compact_number(*item.duration_s, 9) + ": must be > 0");
            } else if (key == "value") {
                item.value = number(key, value);
            }
        }
        for (std::string_view key : rule->required)
            if (std::find(given.begin(), given.end(), key) == given.end())
                fail(std::string(rule->word) + " needs " + std::string(key) + " (it takes " + keys + ")");
        return item;
    }

private:
    std::size_t position_;
    std::string_view text_;
};

}  // namespace

FaultSpec parse_fault_spec(std::string_view text) {
    FaultSpec spec;
    spec.text = std::string(text);
    if (trim(text).empty()) throw UsageError("option --faults: value '" + echoed(text) + "': no fault given");
    const std::vector<std::string_view> items = split(text, ';');
    for (std::size_t n = 0; n < items.size(); ++n) {
        const std::string_view item = trim(items[n]);
        if (item.empty()) {
            if (n + 1 == items.size()) break;  // a trailing ';'
            throw UsageError("option --faults: item " + std::to_string(n + 1) +
                             " is empty (items are separated by ';')");
        }
        spec.items.push_back(ItemParser(n + 1, item).parse());
    }
    return spec;
}

std::vector<pide::sim::SampleFault> resolve_faults(const FaultSpec& spec, double period_s, std::size_t sensor_count,
                                                   double t_end_s) {
    using pide::sim::SampleFault;
    using pide::sim::SampleFaultKind;
    std::vector<SampleFault> faults;
    const std::size_t outlet = sensor_count - 1;
    const auto last_sample = static_cast<std::size_t>(std::floor(t_end_s / period_s + 1e-9));
    for (std::size_t n = 0; n < spec.items.size(); ++n) {
        const FaultItem& item = spec.items[n];
        const ItemParser report(n + 1, item.text);
        SampleFault fault;
        fault.t_s = item.t_s;
        for (const SensorRange& range : item.sensors) {
            if (range.outlet) {
                fault.sensors.push_back(outlet);
                continue;
            }
            if (range.last > outlet)
                report.fail("sensor " + std::to_string(range.last) + " is not one of the " +
                            std::to_string(sensor_count) + " sensors (0 to " + std::to_string(outlet) + ", " +
                            std::to_string(outlet) + " = outlet)");
            for (std::size_t j = range.first; j <= range.last; ++j) fault.sensors.push_back(j);
        }
        std::sort(fault.sensors.begin(), fault.sensors.end());
        fault.sensors.erase(std::unique(fault.sensors.begin(), fault.sensors.end()), fault.sensors.end());
        if (pide::sim::first_fault_sample(item.t_s, period_s) > last_sample)
            report.fail("t = " + compact_number(item.t_s, 9) +
                        " is after the last sample instant of the run (t_end = " + compact_number(t_end_s, 9) + ")");
        const auto covered = [&](double duration_s) {
            const std::size_t steps = pide::sim::samples_within(item.t_s, duration_s, period_s);
            if (steps == 0)
                report.fail("duration = " + compact_number(duration_s, 9) + " covers no sample instant (period " +
                            compact_number(period_s, 9) + ")");
            return steps;
        };
        switch (item.kind) {
        case FaultItemKind::nan:
            fault.kind = SampleFaultKind::nan;
            fault.steps = *item.steps;
            break;
        case FaultItemKind::dropout:
            fault.kind = SampleFaultKind::nan;
            fault.sensors = {outlet};
            fault.steps = covered(*item.duration_s);
            break;
        case FaultItemKind::stuck:
            fault.kind = SampleFaultKind::stuck;
            fault.steps = item.duration_s ? covered(*item.duration_s) : SampleFault::kUntilTheEnd;
            fault.value = item.value.value_or(std::numeric_limits<double>::quiet_NaN());
            break;
        case FaultItemKind::spike:
            fault.kind = SampleFaultKind::spike;
            fault.steps = 1;
            fault.value = *item.value;
            break;
        }
        faults.push_back(std::move(fault));
    }
    return faults;
}

}  // namespace pide::host_sim
