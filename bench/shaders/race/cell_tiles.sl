/* Race workload 3: tiles coloured by cellnoise, separated by smoothstep grout. */
surface cell_tiles(float tiles = 10, grout = 0.06, blur = 0.02;
                   color groutcolor = color(0.2, 0.2, 0.2))
{
    float ss = s * tiles, tt = t * tiles;
    float fs = ss - floor(ss), ft = tt - floor(tt);
    color tile = color cellnoise(ss, tt);
    float gs = smoothstep(grout, grout + blur, fs) * (1 - smoothstep(1 - grout - blur, 1 - grout, fs));
    float gt = smoothstep(grout, grout + blur, ft) * (1 - smoothstep(1 - grout - blur, 1 - grout, ft));
    Ci = mix(groutcolor, tile, gs * gt);
    Oi = 1;
}
