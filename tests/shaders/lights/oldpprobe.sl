/* oldpprobe: the seed's prepainted surface without its texture: Ci is the point it would
 * paint from, the displacement's oldP when there is one (wavy.sl), else P in object space. */
surface oldpprobe()
{
    point Po;
    if (displacement("oldP", Po) == 0)
        Po = transform("object", P);
    Ci = color (xcomp(Po), ycomp(Po), zcomp(Po));
}
