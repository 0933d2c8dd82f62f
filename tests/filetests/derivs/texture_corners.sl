// texture(name, s, t) becomes the four-corner lookup around (s, t): corners
// c − a − b, c + a − b, c + a + b, c − a + b with a = ∂c/∂u·du/2, b = ∂c/∂v·dv/2.
//! test ir
surface texture_corners(string map = "grid.tx"; float ss = 2) {
    Ci = texture(map, s * ss, t);
}

//| surface @texture_corners masked {
//|     param $map u.str {
//|         %0 = const u.str "grid.tx"
//|         store $map, %0
//|     }
//|     param $ss u.f32 {
//|         %1 = const u.f32 2
//|         store $ss, %1
//|     }
//|     global readonly $s v.f32
//|     global readonly $t v.f32
//|     global $Ci v.v3
//|     global readonly $dsdu v.f32
//|     global readonly $dsdv v.f32
//|     global readonly $dtdu v.f32
//|     global readonly $dtdv v.f32
//|     global readonly $du v.f32
//|     global readonly $dv v.f32
//|
//|     %8 = load v.f32 $dsdu
//|     %9 = load v.f32 $dsdv
//|     %10 = load v.f32 $dtdu
//|     %11 = load v.f32 $dtdv
//|     %12 = const u.f32 0
//|     %13 = const u.f32 1
//|     %14 = fcmp.eq v.b %8, %12
//|     %15 = fcmp.eq v.b %9, %12
//|     %16 = and v.b %14, %15
//|     %17 = fcmp.eq v.b %10, %12
//|     %18 = and v.b %16, %17
//|     %19 = fcmp.eq v.b %11, %12
//|     %20 = and v.b %18, %19
//|     %21 = select v.f32 %20, %13, %8
//|     %22 = select v.f32 %20, %13, %11
//|     %25 = load v.f32 $du
//|     %29 = load v.f32 $dv
//|     %2 = load u.str $map
//|     %3 = load v.f32 $s
//|     %4 = load u.f32 $ss
//|     %5 = fmul v.f32 %3, %4
//|     %23 = fmul v.f32 %21, %4
//|     %24 = fmul v.f32 %9, %4
//|     %6 = load v.f32 $t
//|     %26 = fmul v.f32 %23, %25
//|     %27 = const u.f32 0.5
//|     %28 = fmul v.f32 %26, %27
//|     %30 = fmul v.f32 %24, %29
//|     %32 = fmul v.f32 %30, %27
//|     %33 = fsub v.f32 %5, %32
//|     %34 = fadd v.f32 %5, %32
//|     %35 = fsub v.f32 %33, %28
//|     %36 = fadd v.f32 %33, %28
//|     %37 = fadd v.f32 %34, %28
//|     %38 = fsub v.f32 %34, %28
//|     %39 = fmul v.f32 %10, %25
//|     %41 = fmul v.f32 %39, %27
//|     %42 = fmul v.f32 %22, %29
//|     %44 = fmul v.f32 %42, %27
//|     %45 = fsub v.f32 %6, %44
//|     %46 = fadd v.f32 %6, %44
//|     %47 = fsub v.f32 %45, %41
//|     %48 = fadd v.f32 %45, %41
//|     %49 = fadd v.f32 %46, %41
//|     %50 = fsub v.f32 %46, %41
//|     %7 = call v.v3 @texture.c.sffffffff_p(%2, %35, %47, %36, %48, %37, %49, %38, %50) varying
//|     store $Ci, %7
//| }
