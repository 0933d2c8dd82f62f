// A uniform for loop with a varying continue and a varying break: the loop is masked,
// the uniform counter stays uniform and unmasked.
//! test ir mask
surface for_break_continue(float n = 8) {
    uniform float i;
    float sum = 0;
    for (i = 0; i < n; i += 1) {
        if (s * i > 2)
            break;
        if (t > 0.5)
            continue;
        sum += i;
    }
    Ci = sum;
}

//| # after mask
//| surface @for_break_continue masked {
//|     param $n u.f32 {
//|         %0 = const u.f32 8
//|         store $n, %0
//|     }
//|     local $i u.f32
//|     local $sum v.f32
//|     global readonly $s v.f32
//|     global readonly $t v.f32
//|     global $Ci v.v3
//|     mask $loop1.run
//|     mask $loop1.iter
//|
//|     %23 = mask.entry v.b
//|     %1 = const u.f32 0
//|     store $sum, %1
//|     store $i, %1
//|     %4 = load u.f32 $n
//|     %9 = const u.f32 2
//|     %12 = const u.f32 0.5
//|     %18 = const u.f32 1
//|     store $loop1.run, %23
//|     loop {
//|         %24 = load v.b $loop1.run
//|         %3 = load u.f32 $i
//|         %5 = fcmp.lt u.b %3, %4
//|         %25 = mask.and v.b %24, %5
//|         store $loop1.run, %25
//|         %26 = any u.b %25
//|         cond %26
//|     } body {
//|         %27 = load v.b $loop1.run
//|         store $loop1.iter, %27
//|         %6 = load v.f32 $s
//|         %7 = load u.f32 $i
//|         %8 = fmul v.f32 %6, %7
//|         %10 = fcmp.gt v.b %8, %9
//|         %28 = mask.and v.b %27, %10
//|         %29 = any u.b %28
//|         if %29 {
//|             %30 = load v.b $loop1.run
//|             %31 = mask.andnot v.b %30, %28
//|             store $loop1.run, %31
//|             %32 = load v.b $loop1.iter
//|             %33 = mask.andnot v.b %32, %28
//|             store $loop1.iter, %33
//|         }
//|         %34 = load v.b $loop1.iter
//|         %35 = mask.and v.b %27, %34
//|         %11 = load v.f32 $t
//|         %13 = fcmp.gt v.b %11, %12
//|         %36 = mask.and v.b %35, %13
//|         %37 = any u.b %36
//|         if %37 {
//|             %38 = load v.b $loop1.iter
//|             %39 = mask.andnot v.b %38, %36
//|             store $loop1.iter, %39
//|         }
//|         %40 = load v.b $loop1.iter
//|         %41 = mask.and v.b %35, %40
//|         %14 = load v.f32 $sum
//|         %16 = fadd v.f32 %14, %7
//|         store $sum, %16, mask %41
//|     } step {
//|         %42 = load v.b $loop1.run
//|         %17 = load u.f32 $i
//|         %19 = fadd u.f32 %17, %18
//|         %43 = any u.b %42
//|         if %43 {
//|             store $i, %19
//|         }
//|     }
//|     %20 = load v.f32 $sum
//|     %21 = splat v.v3 %20
//|     store $Ci, %21
//| }
