// The 15-point Gauss–Kronrod rule and its embedded 7-point Gauss rule (QUADPACK's qk15),
// written as the doubles nearest to the published 33-digit values.

/** Kronrod nodes on [-1, 1], from the outermost in; the last is 0. */
export const KRONROD_NODES = [
  0.9914553711208126, 0.9491079123427585,
  0.8648644233597691, 0.7415311855993945,
  0.5860872354676911, 0.4058451513773972,
  0.20778495500789848, 0,
];
export const KRONROD_WEIGHTS = [
  0.022935322010529224, 0.06309209262997856,
  0.10479001032225019, 0.14065325971552592,
  0.1690047266392679, 0.19035057806478542,
  0.20443294007529889, 0.20948214108472782,
];
/** Gauss weights for the Kronrod nodes 1, 3, 5, 7. */
export const GAUSS_WEIGHTS = [
  0.1294849661688697, 0.27970539148927664,
  0.3818300505051189, 0.4179591836734694,
];
