/* An ambient light switched by a parameter. Off (the default), the link step folds its only
   write of Cl away; `sljit run --vars Cl` still writes Cl's starting value, zero, as the
   unspecialized shader gives. */
light switchedlight(float on = 0, intensity = 1)
{
    if (on > 0)
        Cl = intensity;
}
