// The seed's pattern: a uniform assigned inside illuminance (once per light), and a
// varying accumulation masked by the light's cone.
//! test ir mask
surface illuminance_uniform_store() {
    color C = 0;
    uniform float count = 0;
    illuminance (P, N, PI / 2) {
        count += 1;
        C += Cl;
    }
    Ci = C / max(count, 1);
}

//| # after mask
//| surface @illuminance_uniform_store masked {
//|     local $C v.v3
//|     local $count u.f32
//|     global $P v.v3
//|     global $N v.v3
//|     global readonly $Cl v.v3
//|     global $Ci v.v3
//|
//|     %20 = mask.entry v.b
//|     %0 = const u.f32 0
//|     %1 = const u.v3 (0, 0, 0)
//|     store $C, %1
//|     store $count, %0
//|     %3 = load v.v3 $P
//|     %4 = load v.v3 $N
//|     %7 = const u.f32 1.5707964
//|     illuminance %3, %4, %7 mask %20 {
//|         %21 = mask.light v.b
//|         %8 = load u.f32 $count
//|         %9 = const u.f32 1
//|         %10 = fadd u.f32 %8, %9
//|         store $count, %10
//|         %11 = load v.v3 $C
//|         %12 = load v.v3 $Cl
//|         %13 = fadd v.v3 %11, %12
//|         store $C, %13, mask %21
//|     }
//|     %14 = load v.v3 $C
//|     %15 = load u.f32 $count
//|     %16 = const u.f32 1
//|     %17 = fmax u.f32 %15, %16
//|     %18 = splat u.v3 %17
//|     %19 = fdiv v.v3 %14, %18
//|     store $Ci, %19
//| }
