// Builds the shading grid of `sljit run`.
#include "tools/grid.h"

#include <cstdlib>

namespace sljit::cli {

bool parse_grid(const std::string& text, GridSize& out) {
    size_t x = text.find('x');
    if (x == std::string::npos) return false;
    char* end = nullptr;
    unsigned long w = std::strtoul(text.c_str(), &end, 10);
    if (end != text.c_str() + x) return false;
    unsigned long h = std::strtoul(text.c_str() + x + 1, &end, 10);
    if (*end || w == 0 || h == 0 || w > 16384 || h > 16384) return false;
    out = {w, h};
    return true;
}

template <typename T> BasicBatch<T> make_grid(GridSize size) {
    size_t n = size.width * size.height;
    BasicBatch<T> b(n);
    auto& P = b.add("P", 3);
    auto& N = b.add("N", 3);
    auto& Ng = b.add("Ng", 3);
    auto& I = b.add("I", 3);
    auto& E = b.add("E", 3);
    auto& dPdu = b.add("dPdu", 3);
    auto& dPdv = b.add("dPdv", 3);
    // The derivatives pass reads the derivatives of I, s and t from these (IR.md §11.1):
    // I = P − E with E fixed, so ∂I = ∂P; s = u and t = v.
    auto& dIdu = b.add("dIdu", 3);
    auto& dIdv = b.add("dIdv", 3);
    auto& dsdu = b.add("dsdu", 1);
    b.add("dsdv", 1);
    b.add("dtdu", 1);
    auto& dtdv = b.add("dtdv", 1);
    auto& Cs = b.add("Cs", 3);
    auto& Os = b.add("Os", 3);
    auto& s = b.add("s", 1);
    auto& t = b.add("t", 1);
    auto& u = b.add("u", 1);
    auto& v = b.add("v", 1);
    auto& du = b.add("du", 1);
    auto& dv = b.add("dv", 1);
    auto& alpha = b.add("alpha", 1);
    auto& ncomps = b.add("ncomps", 1);
    b.add("time", 1);
    b.add("dtime", 1);
    T w = T(size.width), h = T(size.height);
    for (size_t y = 0; y < size.height; ++y) {
        for (size_t x = 0; x < size.width; ++x) {
            size_t i = y * size.width + x;
            T uu = (T(x) + T(0.5)) / w;
            T vv = (T(y) + T(0.5)) / h;
            u.at(0, i) = s.at(0, i) = uu;
            v.at(0, i) = t.at(0, i) = vv;
            dsdu.at(0, i) = dtdv.at(0, i) = T(1);
            du.at(0, i) = T(1) / w;
            dv.at(0, i) = T(1) / h;
            T p[3] = {T(2) * uu - T(1), T(1) - T(2) * vv, T(1)};
            for (int c = 0; c < 3; ++c) {
                P.at(c, i) = p[c];
                I.at(c, i) = p[c]; // E is the origin
                E.at(c, i) = 0;
                N.at(c, i) = Ng.at(c, i) = c == 2 ? T(-1) : T(0);
                dPdu.at(c, i) = dIdu.at(c, i) = c == 0 ? T(2) : T(0);
                dPdv.at(c, i) = dIdv.at(c, i) = c == 1 ? T(-2) : T(0);
                Cs.at(c, i) = Os.at(c, i) = T(1);
            }
            alpha.at(0, i) = T(1);
            ncomps.at(0, i) = T(3);
        }
    }
    return b;
}

std::map<std::string, std::array<float, 16>> grid_spaces() {
    const std::array<float, 16> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    return {{"object", identity}, {"shader", identity}, {"world", identity}};
}

template BasicBatch<float> make_grid<float>(GridSize);
template BasicBatch<double> make_grid<double>(GridSize);

} // namespace sljit::cli
