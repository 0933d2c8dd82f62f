// Line-based ddmin (Zeller and Hildebrandt, "Simplifying and isolating failure-inducing
// input", 2002), simplified to complements only: remove chunks of halving size, keep any
// removal after which the program still fails, until no single line can go.
#include "tests/randgen/minimize.h"

#include <algorithm>
#include <vector>

namespace sljit::randgen {

namespace {

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start < s.size()) {
        size_t nl = s.find('\n', start);
        if (nl == std::string::npos) nl = s.size();
        out.push_back(s.substr(start, nl - start));
        start = nl + 1;
    }
    return out;
}

std::string join(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

} // namespace

std::string minimize(const std::string& source,
                     const std::function<bool(const std::string&)>& still_fails) {
    std::vector<std::string> lines = split_lines(source);
    for (size_t chunk = lines.size() / 2; chunk >= 1; chunk /= 2) {
        bool removed = true;
        while (removed) { // retry this size until nothing more goes
            removed = false;
            for (size_t start = 0; start < lines.size();) {
                std::vector<std::string> trial(lines.begin(), lines.begin() + long(start));
                size_t end = std::min(lines.size(), start + chunk);
                trial.insert(trial.end(), lines.begin() + long(end), lines.end());
                if (still_fails(join(trial))) {
                    lines = std::move(trial);
                    removed = true;
                } else {
                    start += chunk;
                }
            }
        }
        if (chunk == 1) break;
    }
    return join(lines);
}

} // namespace sljit::randgen
