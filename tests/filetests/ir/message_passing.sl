// Message passing: displacement("oldP", Po) writes through an out slot argument.
//! test ir lowered
surface message_passing() {
    point Po = P;
    if (displacement("oldP", Po) == 0)
        Po = transform("object", P);
    Ci = color(xcomp(Po), ycomp(Po), zcomp(Po));
}

//| surface @message_passing {
//|     local $Po v.v3
//|     global $P v.v3
//|     global $Ci v.v3
//|
//|     %0 = load v.v3 $P
//|     store $Po, %0
//|     %1 = const u.str "oldP"
//|     %2 = call.se v.f32 @displacement.f.sa(%1, out $Po) varying
//|     %3 = const u.f32 0
//|     %4 = fcmp.eq v.b %2, %3
//|     if %4 {
//|         %5 = const u.str "object"
//|         %6 = load v.v3 $P
//|         %7 = call v.v3 @transform.p.sp(%5, %6)
//|         store $Po, %7
//|     }
//|     %8 = load v.v3 $Po
//|     %9 = extract v.f32 %8, 0
//|     %10 = load v.v3 $Po
//|     %11 = extract v.f32 %10, 1
//|     %12 = load v.v3 $Po
//|     %13 = extract v.f32 %12, 2
//|     %14 = make3 v.v3 %9, %11, %13
//|     store $Ci, %14
//| }
