#pragma once

// The implementation of slughorn/freetype.hpp: compiled into the library, or into one translation
// unit of a program that defines SLUGHORN_FREETYPE_IMPLEMENTATION before including slughorn/freetype.hpp.

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <unordered_set>
#include <utility>

#include FT_OUTLINE_H
#include FT_TRUETYPE_TABLES_H

#include "../detail/colr_table.hpp"
#include "../detail/contour_builder.hpp"
#include "../detail/parallel_chunks.hpp"
#include "../key.hpp"
#include "../scalar.hpp"
#include "../shape.hpp"

namespace slughorn::freetype {

namespace {

// Unhinted outlines in font units: the conversion to em-space is ours, with a single rounding.
constexpr FT_Int32 OUTLINE_LOAD_FLAGS = FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP;

// The OS/2 version FreeType reports for a font without an OS/2 table.
constexpr FT_UShort OS2_ABSENT = 0xFFFF;

// The first OS/2 version with sCapHeight and sxHeight.
constexpr FT_UShort OS2_VERSION_WITH_HEIGHTS = 2;

// Printable ASCII.
constexpr uint32_t ASCII_FIRST = 32;
constexpr uint32_t ASCII_LAST = 126;

// Glyphs a loading thread should get at least: starting a thread and opening a face of its own
// took 100-270 us on a busy 2-core machine, reading and converting a DejaVu Sans glyph about 3 us,
// so a thread pays off from about 100 glyphs; ASCII and short lists stay on the calling thread.
constexpr std::size_t MIN_GLYPHS_PER_THREAD = 256;

// Glyphs whose boxes give the cap height and x-height when OS/2 lacks them.
constexpr uint32_t CAP_HEIGHT_GLYPH = 'H';
constexpr uint32_t X_HEIGHT_GLYPH = 'x';

// FreeType's message for an error code, from its own error list (FT_Error_String needs a
// FreeType built with FT_CONFIG_OPTION_ERROR_STRINGS, which distributions usually are not).
const char* errorMessage(FT_Error error) {
#undef FTERRORS_H_
#define FT_ERROR_START_LIST switch(error) {
#define FT_ERRORDEF(e, v, s) \
	case v: return s;
#define FT_ERROR_END_LIST }
#include FT_ERRORS_H

	return "unknown FreeType error";
}

void report(const LoadConfig& config, int level, const std::string& message) {
	if(config.log) config.log(level, "slughorn::freetype: " + message);
}

std::string fontName(FT_Face face) {
	return face->family_name ? std::string("font '") + face->family_name + "'" : std::string("the font");
}

// A face to read: not null, and within MAX_FONT_GLYPHS (GlyphKeys sizes a table by num_glyphs).
void requireFace(FT_Face face) {
	if(!face) throw std::invalid_argument("slughorn::freetype: null FT_Face");

	if(face->num_glyphs < 0 || face->num_glyphs > MAX_FONT_GLYPHS)
		throw std::runtime_error("slughorn::freetype: " + fontName(face) + " declares " + std::to_string(face->num_glyphs) +
			" glyphs (num_glyphs), more than MAX_FONT_GLYPHS (" + std::to_string(MAX_FONT_GLYPHS) + ")");
}

// FT_Open_Face's arguments for a font file.
FT_Open_Args pathSource(const std::string& path) {
	FT_Open_Args args{};

	args.flags = FT_OPEN_PATHNAME;
	args.pathname = const_cast<FT_String*>(path.c_str()); // FreeType only reads it

	return args;
}

// An FT_Library with one face, released together (a face is for one thread at a time; so is
// a library's).
class FontFile {
public:
	explicit FontFile(const std::string& path): FontFile(pathSource(path), 0, "font '" + path + "'") {}

	// Face `faceIndex` of `source`; `name` says what it is in the error message.
	FontFile(const FT_Open_Args& source, FT_Long faceIndex, const std::string& name) {
		if(const FT_Error error = FT_Init_FreeType(&_library))
			throw std::runtime_error(std::string("slughorn::freetype: cannot initialize FreeType: ") + errorMessage(error));

		if(const FT_Error error = FT_Open_Face(_library, &source, faceIndex, &_face)) {
			FT_Done_FreeType(_library);

			throw std::runtime_error("slughorn::freetype: cannot open " + name + ": " + errorMessage(error));
		}
	}

	~FontFile() {
		FT_Done_Face(_face);
		FT_Done_FreeType(_library);
	}

	FontFile(const FontFile&) = delete;
	FontFile& operator=(const FontFile&) = delete;

	FT_Face face() const noexcept { return _face; }

private:
	FT_Library _library = nullptr;
	FT_Face _face = nullptr;
};

// One outline command in font units as FT_Outline_Decompose reports it: `points` holds the
// control points (none, one or two) followed by the end point.
struct OutlineCommand {
	enum class Kind : uint8_t { Move, Line, Conic, Cubic };

	Kind kind;
	FT_Vector points[3];
};

using OutlineCommands = std::vector<OutlineCommand>;

int recordMove(const FT_Vector* to, void* user) {
	static_cast<OutlineCommands*>(user)->push_back({OutlineCommand::Kind::Move, {*to, {}, {}}});
	return 0;
}

int recordLine(const FT_Vector* to, void* user) {
	static_cast<OutlineCommands*>(user)->push_back({OutlineCommand::Kind::Line, {*to, {}, {}}});
	return 0;
}

int recordConic(const FT_Vector* control, const FT_Vector* to, void* user) {
	static_cast<OutlineCommands*>(user)->push_back({OutlineCommand::Kind::Conic, {*control, *to, {}}});
	return 0;
}

int recordCubic(const FT_Vector* control1, const FT_Vector* control2, const FT_Vector* to, void* user) {
	static_cast<OutlineCommands*>(user)->push_back({OutlineCommand::Kind::Cubic, {*control1, *control2, *to}});
	return 0;
}

// No shift or delta: the points stay in font units.
const FT_Outline_Funcs OUTLINE_RECORDER = {recordMove, recordLine, recordConic, recordCubic, 0, 0};

// Font-unit commands -> em-space curves (see ContourBuilder), each point p placed at
// placement(p) / unitsPerEm (the placement maps font units to font units: a COLR paint's
// transforms, or a shift).
class CurveBuilder {
public:
	CurveBuilder(double unitsPerEm, const colr::Affine& placement): _unitsPerEm(unitsPerEm), _placement(placement) {}

	// The outline moved right by `shiftX` font units.
	CurveBuilder(double unitsPerEm, double shiftX): CurveBuilder(unitsPerEm, colr::Affine{1, 0, shiftX, 0, 1, 0}) {}

	Curves build(const OutlineCommands& commands) {
		// One curve per line or conic command at most, closing lines included (cubics may add more).
		_contours.reserve(commands.size());

		for(const OutlineCommand& command : commands) {
			const FT_Vector* p = command.points;

			switch(command.kind) {
			case OutlineCommand::Kind::Move: _contours.moveTo(emX(p[0]), emY(p[0])); break;
			case OutlineCommand::Kind::Line: _contours.lineTo(emX(p[0]), emY(p[0])); break;
			case OutlineCommand::Kind::Conic: _contours.quadTo(emX(p[0]), emY(p[0]), emX(p[1]), emY(p[1])); break;
			case OutlineCommand::Kind::Cubic:
				_contours.cubicTo(emX(p[0]), emY(p[0]), emX(p[1]), emY(p[1]), emX(p[2]), emY(p[2]));
				break;
			}
		}

		return _contours.finish();
	}

private:
	colr::Affine::Point placed(const FT_Vector& v) const {
		return _placement.apply({static_cast<double>(v.x), static_cast<double>(v.y)});
	}

	double emX(const FT_Vector& v) const { return placed(v).x / _unitsPerEm; }
	double emY(const FT_Vector& v) const { return placed(v).y / _unitsPerEm; }

	double _unitsPerEm;
	colr::Affine _placement;
	ContourBuilder _contours;
};

// A glyph's box in font units.
struct GlyphBox {
	FT_Pos minX = 0;
	FT_Pos minY = 0;
	FT_Pos maxX = 0;
	FT_Pos maxY = 0;

	GlyphBox() = default;

	explicit GlyphBox(const FT_Glyph_Metrics& m):
		minX(m.horiBearingX), minY(m.horiBearingY - m.height), maxX(m.horiBearingX + m.width), maxY(m.horiBearingY) {}

	bool empty() const noexcept { return maxX <= minX && maxY <= minY; }
	double centerX() const noexcept { return (static_cast<double>(minX) + static_cast<double>(maxX)) * 0.5; }

	void unite(const GlyphBox& other) {
		minX = std::min(minX, other.minX);
		minY = std::min(minY, other.minY);
		maxX = std::max(maxX, other.maxX);
		maxY = std::max(maxY, other.maxY);
	}
};

// A glyph read from the face, not yet converted.
struct LoadedGlyph {
	Key key;
	OutlineCommands commands;
	bool evenOdd = false;
	GlyphBox box;
	FT_Pos advance = 0;
};

// Reads the outline and metrics of glyph `index` into `glyph` (codepoint untouched); the reason
// when it fails to load or is not an outline. `label()` names the glyph in the reason (called
// only for a failure: formatting it for every glyph costs a few percent of the load time).
// Touches nothing but `face` and `glyph`, so that faces of their own can read on several threads.
template<class Label>
std::optional<std::string> outlineFailure(FT_Face face, FT_UInt index, const Label& label, LoadedGlyph& glyph) {
	if(const FT_Error error = FT_Load_Glyph(face, index, OUTLINE_LOAD_FLAGS))
		return "cannot load " + label() + ": " + errorMessage(error);

	const FT_GlyphSlot slot = face->glyph;

	if(slot->format != FT_GLYPH_FORMAT_OUTLINE) return label() + " has no outline (bitmap-only glyph); skipped";

	// Checked before the commands are sized by them (see MAX_GLYPH_POINTS).
	const auto beyondCap = [&](int count, int cap, const char* field, const char* capName) {
		return fontName(face) + ": " + label() + " has " + std::to_string(count) + " outline " + field + ", more than " + capName +
			" (" + std::to_string(cap) + "); skipped";
	};

	if(slot->outline.n_points < 0 || slot->outline.n_points > MAX_GLYPH_POINTS)
		return beyondCap(slot->outline.n_points, MAX_GLYPH_POINTS, "points (n_points)", "MAX_GLYPH_POINTS");

	if(slot->outline.n_contours < 0 || slot->outline.n_contours > MAX_GLYPH_CONTOURS)
		return beyondCap(slot->outline.n_contours, MAX_GLYPH_CONTOURS, "contours (n_contours)", "MAX_GLYPH_CONTOURS");

	glyph.commands.clear();
	glyph.evenOdd = (slot->outline.flags & FT_OUTLINE_EVEN_ODD_FILL) != 0;
	glyph.box = GlyphBox(slot->metrics);
	glyph.advance = slot->metrics.horiAdvance;

	// At most one command per point plus one move per contour: one allocation per glyph.
	glyph.commands.reserve(std::size_t(slot->outline.n_points) + std::size_t(slot->outline.n_contours));

	if(const FT_Error error = FT_Outline_Decompose(&slot->outline, &OUTLINE_RECORDER, &glyph.commands))
		return "cannot decompose " + label() + ": " + errorMessage(error);

	return std::nullopt;
}

// outlineFailure(), the failure logged: false when there was one.
template<class Label>
bool readOutline(FT_Face face, FT_UInt index, const Label& label, const LoadConfig& config, LoadedGlyph& glyph) {
	const std::optional<std::string> failure = outlineFailure(face, index, label, glyph);

	if(failure) report(config, LOG_WARN, *failure);

	return !failure;
}

// FT_Open_Face's arguments for more faces of `face`'s font, one per loading thread, that load
// exactly its outlines: the font's bytes when its stream reads from memory (FreeType's Unix
// build maps font files into memory; memory faces read from memory). None when the stream calls
// a read function, or when state a new face lacks would change the outlines: variation
// coordinates, a transform.
std::optional<FT_Open_Args> siblingSource(FT_Face face) {
	const FT_Stream stream = face->stream;
	FT_Matrix matrix{};
	FT_Vector delta{};

	FT_Get_Transform(face, &matrix, &delta);

	constexpr FT_Fixed ONE = 0x10000;
	const bool transformed = matrix.xx != ONE || matrix.yy != ONE || matrix.xy != 0 || matrix.yx != 0 || delta.x != 0 ||
		delta.y != 0;

	if(!stream || stream->read || !stream->base || FT_HAS_MULTIPLE_MASTERS(face) || transformed) return std::nullopt;

	FT_Open_Args args{};

	args.flags = FT_OPEN_MEMORY;
	args.memory_base = stream->base;
	args.memory_size = static_cast<FT_Long>(stream->size);

	return args;
}

// A requested glyph as read, with the reason when it failed (logged later, in request order),
// and its curves when it was converted as it was read.
struct GlyphRead {
	LoadedGlyph glyph;
	std::optional<std::string> failure;
	Curves curves;
};

// Reads the requested glyphs in `chunks` contiguous runs: run 0 with `face` on the calling
// thread, each other on a thread with a face of its own (siblingSource); a run whose face cannot
// be opened is read with `face` afterwards. One run when the font has no sibling source. With
// `convert`, each glyph is converted in place (no shift) as soon as it is read and its commands'
// buffer goes on to the next glyph, so a run holds one glyph's commands at a time.
std::vector<GlyphRead> readGlyphs(FT_Face face, const std::vector<IndexedGlyph>& requested, std::size_t chunks, bool convert) {
	std::vector<GlyphRead> reads(requested.size());
	const double unitsPerEm = static_cast<double>(face->units_per_EM);
	const auto readRun = [&](FT_Face from, std::size_t c) {
		const auto [begin, end] = chunkRange(requested.size(), chunks, c);
		OutlineCommands spare;

		for(std::size_t i = begin; i < end; i++) {
			const IndexedGlyph& request = requested[i];
			const auto label = [&request] { return request.key.str(); };
			GlyphRead& read = reads[i];

			read.glyph.key = request.key;
			read.glyph.commands = std::move(spare);
			read.failure = outlineFailure(from, FT_UInt(request.glyphIndex), label, read.glyph);

			if(convert && !read.failure) {
				read.curves = CurveBuilder(unitsPerEm, 0.0).build(read.glyph.commands);
				spare = std::move(read.glyph.commands);
			}
		}
	};
	const std::optional<FT_Open_Args> sibling = chunks > 1 ? siblingSource(face) : std::nullopt;

	if(!sibling) chunks = 1;

	// Bytes, not std::vector<bool>: each thread writes its own flag.
	std::vector<uint8_t> unread(chunks, 0);

	runChunks(chunks, [&](std::size_t c) {
		if(c == 0) return readRun(face, c);

		std::optional<FontFile> own;

		try {
			own.emplace(*sibling, face->face_index, "a loading thread's face");
		} catch(const std::runtime_error&) {
			unread[c] = 1;
			return;
		}

		readRun(own->face(), c);
	});

	for(std::size_t c = 1; c < chunks; c++)
		if(unread[c]) readRun(face, c);

	return reads;
}

bool hasScalableOutlines(FT_Face face, const LoadConfig& config) {
	requireFace(face);

	if(!FT_IS_SCALABLE(face) || face->units_per_EM == 0) {
		report(config, LOG_WARN, fontName(face) + " has no scalable outlines; nothing loaded");
		return false;
	}

	return true;
}

// The glyphs of `requested` whose keys are neither in the atlas nor repeated (skips logged).
std::vector<IndexedGlyph> newGlyphs(const std::vector<IndexedGlyph>& requested, const Atlas& atlas, const LoadConfig& config) {
	std::vector<IndexedGlyph> glyphs;
	std::unordered_set<Key> seen;

	// Sized once: a charmap's thousands of keys would otherwise rehash it again and again.
	seen.reserve(requested.size());
	glyphs.reserve(requested.size());

	for(const IndexedGlyph& glyph : requested) {
		if(atlas.getShape(glyph.key) || !seen.insert(glyph.key).second) {
			report(config, LOG_INFO, glyph.key.str() + " is already loaded; skipped");
			continue;
		}

		glyphs.push_back(glyph);
	}

	return glyphs;
}

// Loads one batch (one loader call) of new glyphs: reads each, applies the uniform box, then
// adds them in order. Large batches read and convert on several threads (readGlyphs); the log,
// the strategy and the atlas are called on the calling thread in request order, so the result
// and the log lines are those of a load on one thread.
std::size_t loadBatch(FT_Face face, const std::vector<IndexedGlyph>& requested, Atlas& atlas, const LoadConfig& config) {
	// The uniform box needs every glyph's box before any is converted; otherwise each glyph is
	// converted as it is read.
	const bool convertWhileReading = !config.uniform;
	std::vector<GlyphRead> reads = readGlyphs(face, requested, chunkCount(requested.size(), MIN_GLYPHS_PER_THREAD), convertWhileReading);
	std::vector<LoadedGlyph> glyphs;
	std::vector<Curves> curves;

	glyphs.reserve(reads.size());
	curves.reserve(reads.size());

	for(GlyphRead& read : reads) {
		if(read.failure) report(config, LOG_WARN, *read.failure);
		else {
			glyphs.push_back(std::move(read.glyph));
			curves.push_back(std::move(read.curves));
		}
	}

	// Uniform mode: the union of the outlined glyphs' boxes, and whether advances are tabular.
	std::optional<GlyphBox> shared;
	bool centered = false;

	if(config.uniform) {
		for(const LoadedGlyph& glyph : glyphs) {
			if(glyph.box.empty()) continue;

			if(shared) shared->unite(glyph.box);
			else shared = glyph.box;
		}

		centered = shared && std::any_of(glyphs.begin(), glyphs.end(),
			[&](const LoadedGlyph& glyph) { return glyph.advance != glyphs.front().advance; });

		if(centered)
			report(config, LOG_INFO, "uniform: advances differ; centering " + std::to_string(glyphs.size()) +
				" glyphs horizontally in the shared box");
	}

	const double unitsPerEm = static_cast<double>(face->units_per_EM);
	const auto em = [unitsPerEm](FT_Pos value) { return cv(static_cast<double>(value) / unitsPerEm); };

	// The conversion touches only its own glyph: contiguous runs on several threads.
	if(!convertWhileReading) {
		const std::size_t chunks = chunkCount(glyphs.size(), MIN_GLYPHS_PER_THREAD);

		runChunks(chunks, [&](std::size_t c) {
			const auto [begin, end] = chunkRange(glyphs.size(), chunks, c);

			for(std::size_t i = begin; i < end; i++) {
				const GlyphBox& glyphBox = glyphs[i].box;
				const double shiftX = centered && !glyphBox.empty() ? shared->centerX() - glyphBox.centerX() : 0.0;

				curves[i] = CurveBuilder(unitsPerEm, shiftX).build(glyphs[i].commands);
			}
		});
	}

	std::vector<std::pair<Key, Atlas::ShapeInfo>> entries;
	std::exception_ptr strategyFailure;

	entries.reserve(glyphs.size());

	for(std::size_t i = 0; i < glyphs.size(); i++) {
		const LoadedGlyph& glyph = glyphs[i];
		const GlyphBox& box = shared ? *shared : glyph.box;

		Atlas::ShapeInfo info;
		info.curves = std::move(curves[i]);
		info.autoMetrics = false;
		info.fillRule = glyph.evenOdd ? FillRule::EvenOdd : FillRule::NonZero;
		info.bearingX = em(box.minX);
		info.bearingY = em(box.maxY);
		info.width = em(box.maxX - box.minX);
		info.height = em(box.maxY - box.minY);
		info.advance = em(glyph.advance);

		// A throwing strategy leaves the glyphs before it added, as a load one glyph at a time would.
		try {
			if(config.strategy && !info.curves.empty()) std::tie(info.splitsX, info.splitsY) = config.strategy(info.curves);
		} catch(...) {
			strategyFailure = std::current_exception();
			break;
		}

		entries.emplace_back(glyph.key, std::move(info));
	}

	const std::vector<std::optional<Transform>> results = atlas.addShapes(std::move(entries));

	if(strategyFailure) std::rethrow_exception(strategyFailure);

	const auto added = std::count_if(results.begin(), results.end(), [](const auto& result) { return result.has_value(); });

	return static_cast<std::size_t>(added);
}

// Top of a glyph's box in font units (0 when the font lacks the glyph).
FT_Pos glyphTop(FT_Face face, uint32_t codepoint) {
	const FT_UInt index = FT_Get_Char_Index(face, codepoint);

	if(index == 0 || FT_Load_Glyph(face, index, OUTLINE_LOAD_FLAGS) != 0) return 0;

	return face->glyph->metrics.horiBearingY;
}

} // namespace

FontMetrics readFontMetrics(FT_Face face) {
	requireFace(face);

	FontMetrics metrics;
	metrics.unitsPerEM = face->units_per_EM;

	if(face->units_per_EM == 0) return metrics;

	const double unitsPerEm = static_cast<double>(face->units_per_EM);
	const auto ratio = [unitsPerEm](double value) { return cv(value / unitsPerEm); };

	const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
	const auto* hhea = static_cast<const TT_HoriHeader*>(FT_Get_Sfnt_Table(face, FT_SFNT_HHEA));
	const auto* post = static_cast<const TT_Postscript*>(FT_Get_Sfnt_Table(face, FT_SFNT_POST));
	const bool hasOs2 = os2 && os2->version != OS2_ABSENT;

	double ascender = face->ascender;
	double descender = face->descender;
	double lineGap = static_cast<double>(face->height) - (ascender - descender);

	if(hasOs2 && (os2->sTypoAscender != 0 || os2->sTypoDescender != 0)) {
		ascender = os2->sTypoAscender;
		descender = os2->sTypoDescender;
		lineGap = os2->sTypoLineGap;
	} else if(hhea) {
		ascender = hhea->Ascender;
		descender = hhea->Descender;
		lineGap = hhea->Line_Gap;
	}

	metrics.ascenderRatio = ratio(ascender);
	metrics.descenderRatio = ratio(std::abs(descender));
	metrics.lineGapRatio = ratio(lineGap);

	const bool hasHeights = hasOs2 && os2->version >= OS2_VERSION_WITH_HEIGHTS;

	metrics.capHeightRatio = ratio(static_cast<double>(
		hasHeights && os2->sCapHeight > 0 ? os2->sCapHeight : glyphTop(face, CAP_HEIGHT_GLYPH)));
	metrics.xHeightRatio = ratio(static_cast<double>(
		hasHeights && os2->sxHeight > 0 ? os2->sxHeight : glyphTop(face, X_HEIGHT_GLYPH)));

	metrics.underlinePositionRatio = ratio(post ? post->underlinePosition : face->underline_position);
	metrics.underlineThicknessRatio = ratio(post ? post->underlineThickness : face->underline_thickness);

	return metrics;
}

FontMetrics loadFontMetrics(const std::string& path) {
	const FontFile font(path);

	return readFontMetrics(font.face());
}

namespace {

// The codepoint loaders' batch: each new codepoint by its charmap glyph (missing ones logged).
std::size_t loadCodepoints(FT_Face face, const std::vector<uint32_t>& codepoints, Atlas& atlas, const LoadConfig& config) {
	if(!hasScalableOutlines(face, config)) return 0;

	std::vector<IndexedGlyph> requested;

	requested.reserve(codepoints.size());

	for(const uint32_t codepoint : codepoints) requested.push_back({0, Key(codepoint)});

	std::vector<IndexedGlyph> glyphs = newGlyphs(requested, atlas, config);

	std::erase_if(glyphs, [&](IndexedGlyph& glyph) {
		glyph.glyphIndex = FT_Get_Char_Index(face, glyph.key.codepoint());

		if(glyph.glyphIndex == 0) report(config, LOG_NOTICE, fontName(face) + " has no glyph for " + glyph.key.str() + "; skipped");

		return glyph.glyphIndex == 0;
	});

	return loadBatch(face, glyphs, atlas, config);
}

} // namespace

std::size_t loadGlyphIndices(FT_Face face, const std::vector<IndexedGlyph>& glyphs, Atlas& atlas, const LoadConfig& config) {
	if(!hasScalableOutlines(face, config)) return 0;

	return loadBatch(face, newGlyphs(glyphs, atlas, config), atlas, config);
}

bool loadGlyph(FT_Face face, uint32_t codepoint, Atlas& atlas, const LoadConfig& config) {
	return loadCodepoints(face, {codepoint}, atlas, config) == 1;
}

std::size_t loadGlyphRange(FT_Face face, uint32_t first, uint32_t last, Atlas& atlas, const LoadConfig& config) {
	std::vector<uint32_t> codepoints;

	for(uint64_t codepoint = first; codepoint <= last; codepoint++) codepoints.push_back(static_cast<uint32_t>(codepoint));

	return loadCodepoints(face, codepoints, atlas, config);
}

std::size_t loadGlyphs(FT_Face face, const std::vector<uint32_t>& codepoints, Atlas& atlas, const LoadConfig& config) {
	return loadCodepoints(face, codepoints, atlas, config);
}

std::size_t loadAllGlyphs(FT_Face face, Atlas& atlas, const LoadConfig& config) {
	requireFace(face);

	std::vector<uint32_t> codepoints;
	FT_UInt index = 0;

	for(FT_ULong codepoint = FT_Get_First_Char(face, &index); index != 0; codepoint = FT_Get_Next_Char(face, codepoint, &index))
		codepoints.push_back(static_cast<uint32_t>(codepoint));

	return loadCodepoints(face, codepoints, atlas, config);
}

namespace {

constexpr uint32_t NO_CODEPOINT = std::numeric_limits<uint32_t>::max();

} // namespace

GlyphKeys::GlyphKeys(FT_Face face, uint32_t keyOffset): _keyOffset(keyOffset) {
	requireFace(face);

	_lowestCodepoint.assign(std::size_t(face->num_glyphs), NO_CODEPOINT);

	FT_UInt index = 0;

	for(FT_ULong codepoint = FT_Get_First_Char(face, &index); index != 0; codepoint = FT_Get_Next_Char(face, codepoint, &index)) {
		if(index < _lowestCodepoint.size() && codepoint < _lowestCodepoint[index]) _lowestCodepoint[index] = static_cast<uint32_t>(codepoint);
	}
}

Key GlyphKeys::codepointKey(uint32_t codepoint) const {
	if(codepoint > std::numeric_limits<uint32_t>::max() - _keyOffset)
		throw std::overflow_error("slughorn::freetype::GlyphKeys: key offset " + std::to_string(_keyOffset) + " + codepoint " +
			std::to_string(codepoint) + " exceeds 32 bits");

	return Key(_keyOffset + codepoint);
}

Key GlyphKeys::glyphKey(uint32_t glyphIndex) const {
	if(glyphIndex < _lowestCodepoint.size() && _lowestCodepoint[glyphIndex] != NO_CODEPOINT) return codepointKey(_lowestCodepoint[glyphIndex]);

	return Key("gid:" + std::to_string(_keyOffset) + ":" + std::to_string(glyphIndex));
}

std::size_t loadAsciiFont(const std::string& path, Atlas& atlas, const LoadConfig& config) {
	const FontFile font(path);

	return loadGlyphRange(font.face(), ASCII_FIRST, ASCII_LAST, atlas, config);
}

std::size_t loadFontGlyphs(
	const std::string& path, const std::vector<uint32_t>& codepoints, Atlas& atlas, const LoadConfig& config) {
	const FontFile font(path);

	return loadCodepoints(font.face(), codepoints, atlas, config);
}

std::size_t loadAllFontGlyphs(const std::string& path, Atlas& atlas, const LoadConfig& config) {
	const FontFile font(path);

	return loadAllGlyphs(font.face(), atlas, config);
}

} // namespace slughorn::freetype
