// The share queries every engine is asked about: the defaults and SPEC's extremes.

export interface EngineQuery {
  label: string;
  query: string;
}

const SEED = "seed=misty-heron-42";

export const ENGINE_QUERIES: readonly EngineQuery[] = [
  { label: "defaults", query: SEED },
  { label: "T=0.001", query: `${SEED}&T=0.001` },
  { label: "T=10000", query: `${SEED}&T=10000` },
  { label: "huge bounds", query: `${SEED}&x0=-1000000000&x1=1000000000&y0=-1000000000&y1=1000000000` },
  { label: "n=1", query: `${SEED}&n=1` },
  { label: "emoji seed", query: "seed=🌀loop" },
  { label: "r=100000", query: `${SEED}&r=100000` },
  { label: "many keys", query: `${SEED}&n=40&r=2000&T=0.25&x0=-50&x1=50&y0=-20&y1=20&v=3&a=1.5` },
  { label: "track", query: `${SEED}&n=10&track=20&gap=10` },
  { label: "track, kmax, wide", query: `${SEED}&n=14&track=12&gap=6&kmax=0.08&x0=-500&x1=500&y0=-200&y1=200` },
  {
    label: "via link",
    query: `${SEED}&via=10,-20,3,4,0.5,-0.25;-30,15,0,-2,1e-7,0;5,25,-0,0.1,2,999999.9999999999`,
  },
];
