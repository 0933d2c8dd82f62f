// What a shader asks of the renderer and its scene: attribute(), option(), rendererinfo(),
// incident()/opposite(), depth(), trace(), occlusion(), indirectdiffuse(), transmission(),
// rayinfo(), the point clouds of bake3d() and texture3d(). A run of the interpreter has no
// RenderMan scene around it (no RIB attributes or options, no geometry to trace, no interior
// or exterior volumes, no point-cloud files), so these give what PRMan
// gives in an empty world: a lookup of a name nobody set fails (result 0, variable unchanged),
// rays escape (trace is black, occlusion 0, indirectdiffuse black, transmission white), and
// depth uses RI's default clipping range; no point cloud or bake file is written or read.
#include "jit/interp/builtins.h"

namespace sljit::interp {

namespace {

// RI Spec 3.1 §4.1.1: the default clipping planes are RI_EPSILON and RI_INFINITY.
constexpr double kNearClip = 1e-10;
constexpr double kFarClip = 1e30;

const char* kRendererName = "sljit";
constexpr float kVersion[4] = {0, 1, 0, 0}; // major, minor, patch, build
const char* kVersionString = "0.1.0";

template <typename T> void set_result(CallCtx<T>& c, T x) {
    for (uint32_t i = 0; i < c.width(); ++i) c.result->at(0, i) = x;
}

// A lookup whose answer nobody provides: 0, and the variable keeps its value.
template <typename T> BuiltinFn<T> not_found() {
    return [](CallCtx<T>& c) { set_result(c, T(0)); };
}

// rendererinfo("renderer" | "version" | "versionstring", var): 1 when the name is known and
// the variable's type fits (a string; a float[4]), else 0.
template <typename T> void rendererinfo(CallCtx<T>& c) {
    const std::string& name = c.s(0);
    Value<T>* var = c.outs.size() > 1 ? c.outs[1] : nullptr;
    bool found = false;
    if (var && var->kind == ir::Kind::Str && (name == "renderer" || name == "versionstring")) {
        var->s.assign(1, name == "renderer" ? kRendererName : kVersionString);
        found = true;
    } else if (var && var->kind == ir::Kind::F32 && var->elems == 4 && name == "version") {
        for (uint32_t e = 0; e < 4; ++e)
            for (uint32_t i = 0; i < var->width; ++i)
                if (!var->varying || c.active(i)) var->f[size_t(e) * var->width + i] = T(kVersion[e]);
        found = true;
    }
    set_result(c, found ? T(1) : T(0));
}

// rayinfo(name, var) (PRMan 13): every point is shaded from the camera, so the ray's depths
// ("depth" and its diffuse, specular and shadow counts) are 0. Another name, or a variable
// that is not a float, fails: 0, and the variable keeps its value.
template <typename T> void rayinfo(CallCtx<T>& c) {
    const std::string& name = c.s(0);
    Value<T>* var = c.outs.size() > 1 ? c.outs[1] : nullptr;
    bool depth = name == "depth" || name == "diffusedepth" || name == "speculardepth" ||
                 name == "shadowdepth";
    bool found = depth && var && var->kind == ir::Kind::F32 && var->elems == 1;
    if (found)
        for (uint32_t i = 0; i < var->width; ++i)
            if (!var->varying || c.active(i)) var->f[i] = T(0);
    set_result(c, found ? T(1) : T(0));
}

} // namespace

template <typename T> void add_renderer_builtins(BuiltinTable<T>& t) {
    t["attribute.f.sa"] = not_found<T>();
    t["option.f.sa"] = not_found<T>();
    t["incident.f.sa"] = not_found<T>();
    t["opposite.f.sa"] = not_found<T>();
    t["rendererinfo.f.sa"] = rendererinfo<T>;
    // depth(P): P's camera-space z ("current" is camera space) mapped so that the near clip
    // plane is 0 and the far one 1.
    t["depth.f.p"] = per_lane_f<T>([](CallCtx<T>& c, uint32_t i) {
        return T((double(c.v(0, i).z) - kNearClip) / (kFarClip - kNearClip));
    });
    auto escaped = [](CallCtx<T>& c) {
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, {T(0), T(0), T(0)});
    };
    t["trace.c.pv"] = escaped;
    t["trace.c.pv_p"] = escaped;
    t["occlusion.f.pnf_p"] = not_found<T>();
    t["occlusion.f.spnf_p"] = not_found<T>(); // no map file: nothing occludes
    // Nothing lies between two points, so all light passes.
    t["transmission.c.pp_p"] = [](CallCtx<T>& c) {
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, {T(1), T(1), T(1)});
    };
    t["rayinfo.f.sa"] = rayinfo<T>;
    auto black = [](CallCtx<T>& c) {
        for (uint32_t i = 0; i < c.width(); ++i) c.result->set3(i, {T(0), T(0), T(0)});
    };
    t["indirectdiffuse.c.pnf_p"] = black;
    t["indirectdiffuse.c.sn_p"] = black; // the image-based form: no prefiltered map
    t["photonmap.c.spn_p"] = black;      // no photon map file
    t["subsurface.c.pn_p"] = black;      // no point cloud of irradiance
    // Point clouds and bake files: no file is written (bake3d answers 0, bake nothing) and
    // none is read, so texture3d finds nothing: 0, its output variables unchanged.
    t["bake3d.f.sspn_p"] = not_found<T>();
    t["texture3d.f.spn_p"] = not_found<T>();
    t["bake.x.sff_a"] = [](CallCtx<T>&) {};
}

template void add_renderer_builtins<float>(BuiltinTable<float>&);
template void add_renderer_builtins<double>(BuiltinTable<double>&);

} // namespace sljit::interp
