// environment(name, R) and shadow(name, P) become their four-point forms around R and P.
// ∂I/∂u comes from the hidden global dIdu; ∂P/∂u is dPdu.
//! test ir
surface environment_shadow(string env = "sky.tx", shad = "lamp.shad") {
    Ci = environment(env, I) * shadow(shad, P);
}

//| surface @environment_shadow masked {
//|     param $env u.str {
//|         %0 = const u.str "sky.tx"
//|         store $env, %0
//|     }
//|     param $shad u.str {
//|         %1 = const u.str "lamp.shad"
//|         store $shad, %1
//|     }
//|     global readonly $I v.v3
//|     global $P v.v3
//|     global $Ci v.v3
//|     global readonly $dIdu v.v3
//|     global readonly $dIdv v.v3
//|     global readonly $du v.f32
//|     global readonly $dv v.f32
//|     global readonly $dPdu v.v3
//|     global readonly $dPdv v.v3
//|
//|     %10 = load v.v3 $dIdu
//|     %11 = load v.v3 $dIdv
//|     %12 = load v.f32 $du
//|     %18 = load v.f32 $dv
//|     %30 = load v.v3 $dPdu
//|     %31 = load v.v3 $dPdv
//|     %2 = load u.str $env
//|     %3 = load v.v3 $I
//|     %13 = splat v.v3 %12
//|     %14 = fmul v.v3 %10, %13
//|     %16 = const u.v3 (0.5, 0.5, 0.5)
//|     %17 = fmul v.v3 %14, %16
//|     %19 = splat v.v3 %18
//|     %20 = fmul v.v3 %11, %19
//|     %23 = fmul v.v3 %20, %16
//|     %24 = fsub v.v3 %3, %23
//|     %25 = fadd v.v3 %3, %23
//|     %26 = fsub v.v3 %24, %17
//|     %27 = fadd v.v3 %24, %17
//|     %28 = fadd v.v3 %25, %17
//|     %29 = fsub v.v3 %25, %17
//|     %4 = call v.v3 @environment.c.svvvv_p(%2, %26, %27, %28, %29) varying
//|     %5 = load u.str $shad
//|     %6 = load v.v3 $P
//|     %33 = fmul v.v3 %30, %13
//|     %36 = fmul v.v3 %33, %16
//|     %38 = fmul v.v3 %31, %19
//|     %41 = fmul v.v3 %38, %16
//|     %42 = fsub v.v3 %6, %41
//|     %43 = fadd v.v3 %6, %41
//|     %44 = fsub v.v3 %42, %36
//|     %45 = fadd v.v3 %42, %36
//|     %46 = fadd v.v3 %43, %36
//|     %47 = fsub v.v3 %43, %36
//|     %7 = call v.f32 @shadow.f.spppp_p(%5, %44, %45, %46, %47) varying
//|     %8 = splat v.v3 %7
//|     %9 = fmul v.v3 %4, %8
//|     store $Ci, %9
//| }
