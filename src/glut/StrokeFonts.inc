// Placeholder until the stroke data is generated: advances only.
const StrokeGlyph kStrokeRomanGlyphs[128] = {};
const StrokeGlyph kStrokeMonoRomanGlyphs[128] = {};
