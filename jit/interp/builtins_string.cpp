// String built-ins on uniform strings: printf, format, concat, match, shadername. printf with varying
// arguments prints once per active lane, with only uniform ones once (as the first active
// lane's text); print_order.h orders the texts point by point.
#include "jit/interp/builtins.h"
#include "jit/interp/print_order.h"

#include <cmath>
#include <cstdio>
#include <regex>

namespace sljit::interp {

namespace {

// One conversion ("%8.3f") applied to a number.
std::string format_number(const std::string& spec, char conv, double x) {
    char buf[512];
    if (conv == 'd' || conv == 'i') {
        long long v = std::isfinite(x) ? static_cast<long long>(x) : 0;
        std::snprintf(buf, sizeof buf, (spec + "lld").c_str(), v);
    } else {
        std::snprintf(buf, sizeof buf, (spec + conv).c_str(), x);
    }
    return buf;
}

// SL's printf format on lane i: %f %g %e %d %i take a float; %p %c %n %v a triple printed
// as "x y z"; %m a matrix (16 numbers); %s a string; %% a percent. Flags, width and precision
// pass through to each number. Missing arguments print as nothing.
template <typename T> std::string format_lane(const CallCtx<T>& c, uint32_t i) {
    const std::string& f = c.s(0);
    std::string out;
    size_t arg = 1;
    for (size_t k = 0; k < f.size(); ++k) {
        if (f[k] != '%') {
            out += f[k];
            continue;
        }
        size_t j = k + 1;
        while (j < f.size() && std::string_view("-+ #0123456789.").find(f[j]) != std::string_view::npos) ++j;
        if (j >= f.size()) {
            out += f.substr(k);
            break;
        }
        const std::string spec = f.substr(k, j - k);
        const char conv = f[j];
        k = j;
        if (conv == '%') {
            out += '%';
            continue;
        }
        if (arg >= c.args.size()) continue;
        const Value<T>& a = c.arg(arg++);
        if (a.kind == ir::Kind::Str) {
            out += a.str();
            continue;
        }
        if (a.kind == ir::Kind::B) {
            out += a.bit(i) ? "1" : "0";
            continue;
        }
        const bool number = conv == 'f' || conv == 'g' || conv == 'e' || conv == 'd' || conv == 'i';
        const char nconv = number ? conv : 'g';
        for (int comp = 0; comp < a.comps(); ++comp) {
            if (comp) out += ' ';
            out += format_number(spec, nconv, double(a.get(comp, i)));
        }
    }
    return out;
}

template <typename T> bool any_varying(const CallCtx<T>& c) {
    for (const Value<T>* a : c.args)
        if (a->varying) return true;
    return false;
}

} // namespace

template <typename T> void add_string_builtins(BuiltinTable<T>& t) {
    t["printf.x.s_a"] = [](CallCtx<T>& c) {
        const bool varying = any_varying(c);
        for (uint32_t i = 0; i < c.lanes; ++i) {
            if (!c.active(i)) continue;
            PrintOrder::print(*c.options, c.options->first_point_index + i, format_lane(c, varying ? i : 0));
            if (!varying) break;
        }
    };
    t["format.s.s_a"] = [](CallCtx<T>& c) { c.result->s[0] = format_lane(c, 0); };
    t["concat.s.ss_"] = [](CallCtx<T>& c) {
        std::string s;
        for (const Value<T>* a : c.args) s += a->str();
        c.result->s[0] = s;
    };
    // shadername(): this shader's name; shadername(kind): the group's shader of that kind
    // ("surface", "displacement", "atmosphere" or "volume", "light": the current light inside
    // illuminance), this shader when it is of that kind, else "".
    t["shadername.s."] = [](CallCtx<T>& c) { c.result->s[0] = c.fn->name; };
    t["shadername.s.s"] = [](CallCtx<T>& c) {
        ir::ShaderKind kind;
        const std::string& asked = c.s(0);
        c.result->s[0].clear();
        if (!ir::shader_kind_by_name(asked == "atmosphere" ? "volume" : asked, kind)) return;
        const ir::Function* named = kind == c.fn->kind ? c.fn : nullptr;
        if (!named && kind == ir::ShaderKind::Light && c.light) named = c.light->params.fn;
        if (!named && c.group) named = c.group->shader(kind).fn;
        if (named) c.result->s[0] = named->name;
    };
    // match(pattern, subject): 1 when the regular expression (POSIX extended) matches some
    // part of subject; a malformed pattern warns and gives 0.
    t["match.f.ss"] = [](CallCtx<T>& c) {
        T r = T(0);
        try {
            std::regex re(c.s(0), std::regex::extended);
            r = std::regex_search(c.s(1), re) ? T(1) : T(0);
        } catch (const std::regex_error&) {
            c.warn("match: malformed pattern \"" + c.s(0) + "\"");
        }
        for (uint32_t i = 0; i < c.width(); ++i) c.result->at(0, i) = r;
    };
}

template void add_string_builtins<float>(BuiltinTable<float>&);
template void add_string_builtins<double>(BuiltinTable<double>&);

} // namespace sljit::interp
