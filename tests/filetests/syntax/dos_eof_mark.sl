// Old DOS shader files end with the 0x1a end-of-file mark: it is white space.
//! test check
surface dos_eof_mark() {
    Ci = Cs;
}
