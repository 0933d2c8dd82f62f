// A message into a variable declared varying keeps it varying (the value may differ per
// point), even when every argument of the call is uniform; into a uniform one it stays uniform.
//! test ir
surface message_varying_target(varying float vp = 2) {
    float v = -1;
    uniform float w = -1;
    surface("vp", v);
    displacement("vp", w);
    Ci = color(v, w, 0);
}

//| surface @message_varying_target masked {
//|     param $vp v.f32 {
//|         %0 = const u.f32 2
//|         store $vp, %0
//|     }
//|     local $v.1 v.f32
//|     local $w u.f32
//|     global $Ci v.v3
//|
//|     %2 = const u.f32 -1
//|     store $v.1, %2
//|     store $w, %2
//|     %5 = const u.str "vp"
//|     %6 = call.se v.f32 @surface.f.sa(%5, out $v.1) varying
//|     %8 = call.se u.f32 @displacement.f.sa(%5, out $w)
//|     %9 = load v.f32 $v.1
//|     %10 = load u.f32 $w
//|     %11 = const u.f32 0
//|     %12 = make3 v.v3 %9, %10, %11
//|     store $Ci, %12
//| }
