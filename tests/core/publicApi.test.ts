// The core's public API is a promise (semver): this lists it, names and documentation, so that
// a change to it is made on purpose, here, and not by an export that slipped in.

import { fileURLToPath } from "node:url";
import ts from "typescript";
import { beforeAll, describe, expect, it } from "vitest";

const VALUES = [
  "AXIDRAW_DEFAULTS",
  "DEFAULT_PARAMS",
  "FORMAT_KEY",
  "FORMAT_VERSION",
  "LIMITS",
  "MAX_ATTEMPTS",
  "MAX_MAP_PIXELS",
  "ORDERED_PAIRS",
  "PARAM_SPEC",
  "PARAM_SPECS",
  "PNG_JSON_LIMIT",
  "RETIMED_COLUMNS",
  "SEED_KEY",
  "STRAIGHT_FRACTION",
  "TRACK_MARGIN",
  "TRACK_VIA_POINTS",
  "TRAJECTORY_COLUMNS",
  "VIA_KEY",
  "buildContour",
  "checkSeed",
  "checkTrackOptions",
  "contourFromData",
  "contourStats",
  "contourTransfer",
  "correctParam",
  "describeRange",
  "drawViaPoints",
  "embedSnippets",
  "evenlySpacedPoints",
  "fileMetadata",
  "flattenContour",
  "fromFile",
  "fromJSON",
  "generate",
  "generateTrack",
  "generatedFromData",
  "generatedTransfer",
  "handTrack",
  "interpolateViaPoints",
  "linkComment",
  "naiveRandomPoints",
  "parseQuery",
  "plotTime",
  "quinticCoefficients",
  "randomPoints",
  "randomSeedWord",
  "replaceViaPoints",
  "resolveParams",
  "retime",
  "retimedCSVChunks",
  "samplePointsAtFractions",
  "samplePointsAtTimeFractions",
  "sampleRetimed",
  "sampleTrajectory",
  "seedProblem",
  "subdivideViaPoints",
  "toCSV",
  "toCoefficientCSV",
  "toJSON",
  "toPlotSheet",
  "toQuery",
  "toRetimedCSV",
  "toRetimedJSON",
  "toRosMap",
  "toSVG",
  "toTrackJSON",
  "toTrackSVG",
  "toTrajectoryCSV",
  "toTrajectoryJSON",
  "toTumCSV",
  "trackEdges",
  "trackStart",
  "trackStats",
  "trajectoryCSVChunks",
  "trajectoryJSONChunks",
  "withPNGMetadata",
  "withViaPoints",
];

const TYPES = [
  "Box",
  "Contour",
  "ContourData",
  "ContourParams",
  "ContourPoint",
  "ContourStats",
  "EmbedSnippets",
  "Extreme",
  "FileMetadata",
  "FileOptions",
  "Generated",
  "GeneratedData",
  "GeneratedTrack",
  "PaperSize",
  "ParamName",
  "ParamSpec",
  "ParsedFile",
  "ParsedJSON",
  "ParsedQuery",
  "Phase",
  "PhaseKind",
  "PlotSheetOptions",
  "PlotSpeeds",
  "PlotTime",
  "Polyline",
  "Random",
  "RebuildOptions",
  "RetimeLimits",
  "RetimedColumn",
  "RetimedOptions",
  "RetimedTable",
  "RosMap",
  "RosMapOptions",
  "SVGOptions",
  "SegmentCoefficients",
  "Sextuple",
  "SpeedProfile",
  "TrackCondition",
  "TrackEdges",
  "TrackInfo",
  "TrackLoop",
  "TrackOptions",
  "TrackSVGOptions",
  "TrackStart",
  "TrackStats",
  "Trajectory",
  "TrajectoryColumn",
  "TrajectoryOptions",
  "Transfer",
  "TumCSVOptions",
  "Vec2",
  "ViaPoint",
  "ViaPointChange",
];

const CONTOUR_MEMBERS = [
  "accelerationAt",
  "bounds",
  "curvatureAt",
  "jerkAt",
  "length",
  "lengthAt",
  "period",
  "pointAt",
  "pointAtLength",
  "segmentCoefficients",
  "stepSize",
  "tAtLength",
  "velocityAt",
  "viaPointCount",
  "viaPoints",
  "writePointAt",
  "writePointAtLength",
];

/** The functions whose documentation shows a use. */
const WITH_EXAMPLE = [
  "generateTrack",
  "trackStats",
  "buildContour",
  "contourFromData",
  "contourStats",
  "contourTransfer",
  "evenlySpacedPoints",
  "fileMetadata",
  "flattenContour",
  "fromFile",
  "fromJSON",
  "generate",
  "generatedFromData",
  "generatedTransfer",
  "interpolateViaPoints",
  "parseQuery",
  "randomPoints",
  "replaceViaPoints",
  "retime",
  "samplePointsAtFractions",
  "samplePointsAtTimeFractions",
  "sampleRetimed",
  "sampleTrajectory",
  "subdivideViaPoints",
  "toCoefficientCSV",
  "toJSON",
  "toQuery",
  "toRetimedCSV",
  "toSVG",
  "toTrajectoryCSV",
  "toTrajectoryJSON",
  "trajectoryCSVChunks",
  "withViaPoints",
];

const index = fileURLToPath(new URL("../../src/core/index.ts", import.meta.url));
let checker: ts.TypeChecker;
let exported: Map<string, ts.Symbol>;

beforeAll(() => {
  const program = ts.createProgram([index], {
    target: ts.ScriptTarget.ES2022,
    module: ts.ModuleKind.ESNext,
    moduleResolution: ts.ModuleResolutionKind.Bundler,
    allowImportingTsExtensions: true,
    noEmit: true,
    strict: true,
    skipLibCheck: true,
    types: [],
  });
  checker = program.getTypeChecker();
  const module = checker.getSymbolAtLocation(program.getSourceFile(index)!)!;
  exported = new Map(
    checker.getExportsOfModule(module).map((s) => {
      const target = s.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(s) : s;
      return [s.name, target];
    }),
  );
});

const isValue = (s: ts.Symbol) => (s.flags & ts.SymbolFlags.Value) !== 0;
const documented = (s: ts.Symbol) =>
  ts.displayPartsToString(s.getDocumentationComment(checker)).trim() !== "" || s.getJsDocTags(checker).length > 0;

describe("the core's public API (src/core/index.ts)", () => {
  it("exports exactly these values and types", () => {
    const names = [...exported.keys()];
    expect(names.filter((n) => isValue(exported.get(n)!)).sort()).toEqual(VALUES);
    expect(names.filter((n) => !isValue(exported.get(n)!)).sort()).toEqual(TYPES);
  });

  it("exports exactly these values at run time", async () => {
    expect(Object.keys(await import("../../src/core/index.ts")).sort()).toEqual(VALUES);
  });

  it("shows only these members on Contour", () => {
    const contour = checker.getDeclaredTypeOfSymbol(exported.get("Contour")!);
    expect(
      checker
        .getPropertiesOfType(contour)
        .map((p) => p.name)
        .sort(),
    ).toEqual(CONTOUR_MEMBERS);
  });

  it("documents every export, every Contour member, each function's parameters and result", () => {
    const undocumented: string[] = [];
    for (const [name, symbol] of exported) {
      if (!documented(symbol)) undocumented.push(name);
      if (!(symbol.flags & ts.SymbolFlags.Function)) continue;
      const tags = symbol.getJsDocTags(checker);
      const params = tags.filter((t) => t.name === "param").map((t) => ts.displayPartsToString(t.text).split(/\s/)[0]);
      const declaration = symbol.valueDeclaration as ts.FunctionDeclaration;
      for (const p of declaration.parameters) {
        if (!params.includes(p.name.getText())) undocumented.push(`${name}(@param ${p.name.getText()})`);
      }
      if (!tags.some((t) => t.name === "returns")) undocumented.push(`${name}(@returns)`);
      if (WITH_EXAMPLE.includes(name) && !tags.some((t) => t.name === "example")) {
        undocumented.push(`${name}(@example)`);
      }
    }
    const contour = checker.getDeclaredTypeOfSymbol(exported.get("Contour")!);
    for (const member of checker.getPropertiesOfType(contour)) {
      if (!documented(member)) undocumented.push(`Contour.${member.name}`);
    }
    expect(undocumented).toEqual([]);
  });
});
