// slughorn in your own engine: EGL, raw OpenGL 3.3 and the project's shaders/, no scene graph.
// Load a font, lay out text, build the atlas, upload its two textures, draw one quad per glyph,
// read the pixels back and write a PNG.
//
//   slughorn-gl [out.png] [--cpu ref.png]   (--cpu: the CPU renderer's image of the same text)

#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <slughorn/canvas.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/detail/texture_layout.hpp>
#include <slughorn/freetype.hpp>
#include <slughorn/ray_walk.hpp>

namespace {

using namespace slughorn::literals;

constexpr int W = 512;
constexpr int H = 128;
// The background, as 8-bit values (what the clear stores): the text is blended over it.
constexpr float BG[3] = {20 / 255.0f, 23 / 255.0f, 28 / 255.0f};

// An EGL display with no window system: Mesa's surfaceless platform (llvmpipe, Mesa's GPU
// drivers), else the first EGL device (NVIDIA's driver has no surfaceless platform).
EGLDisplay headlessDisplay() {
	EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);

	if(display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;

	const auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
	EGLDeviceEXT device = nullptr;
	EGLint devices = 0;

	if(!queryDevices || !queryDevices(1, &device, &devices) || devices == 0) return EGL_NO_DISPLAY;

	display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);

	return display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr) ? display : EGL_NO_DISPLAY;
}

// 1. A GL 3.3 core context on a pbuffer.
void createContext() {
	EGLDisplay display = headlessDisplay();
	const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
	const EGLint surfaceAttributes[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
	const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
	EGLConfig config = nullptr;
	EGLint configs = 0;

	if(display == EGL_NO_DISPLAY) throw std::runtime_error("no headless EGL display (surfaceless or device platform)");
	if(!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs == 0 || !eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("no EGL config for OpenGL");

	EGLSurface surface = eglCreatePbufferSurface(display, config, surfaceAttributes);
	EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);

	if(surface == EGL_NO_SURFACE || context == EGL_NO_CONTEXT || !eglMakeCurrent(display, surface, surface, context)) throw std::runtime_error("no OpenGL 3.3 core context");
}

std::string readFile(const std::string& name) {
	std::ifstream file(SLUGHORN_SHADER_DIR "/" + name);
	std::ostringstream text;

	if(!file) throw std::runtime_error("cannot read shader " + name);

	text << file.rdbuf();

	return text.str();
}

// 2. The shaders, as osgSlug assembles them: a #version, the #defines, then the files in order.
// Every optional coverage path is compiled in (osgSlug compiles only those its shapes use).
GLuint compile(GLenum stage, const std::string& defines, std::initializer_list<const char*> files) {
	std::string text = "#version 330\n" + defines;

	for(const char* file : files) text += readFile(file);

	const char* source = text.c_str();
	const GLuint shader = glCreateShader(stage);
	GLint ok = 0;
	char log[4096] = "";

	glShaderSource(shader, 1, &source, nullptr);
	glCompileShader(shader);
	glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);

	if(!ok) {
		glGetShaderInfoLog(shader, sizeof log, nullptr, log);

		throw std::runtime_error(std::string("shader: ") + log);
	}

	return shader;
}

GLuint uploadTexture(const slughorn::Atlas::TextureData& t, GLint internalFormat, GLenum format, GLenum type) {
	GLuint texture = 0;

	glGenTextures(1, &texture);
	glBindTexture(GL_TEXTURE_2D, texture);
	glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
	glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
	glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, GLsizei(t.width), GLsizei(t.height), 0, format, type, t.bytes.data());

	return texture;
}

// 3. What slug_gl3.vert.glsl reads per vertex (the same for a quad's four corners but the first
// two). Flat colors only: a gradient layer also needs gradientMeta/Xform (osgSlug's layerRecord).
struct Vertex {
	float position[4]; // object-space corner, w = 1-based layer index
	float em[4];       // shape-local coordinate, corner uv
	float color[4];
	float bandXform[4];
	GLuint shapeData[4];
	float effectData[4]; // (effect id, 0, em-to-object scale, effect param)
	float gradientMeta[4];
	float gradientXform[4];
	float frame[4];
	float walk[4];
};

// The shape's record (the layout slug_coverage.glsl documents; FORMAT.md has the band texture).
void shapeRecord(const slughorn::Atlas& atlas, const slughorn::Shape& s, Vertex& v) {
	namespace layout = slughorn::layout;
	const slughorn::Atlas::TextureData& bands = atlas.getBandTextureData();
	const GLuint base = s.bandTexY * bands.width + s.bandTexX;
	const auto channel = [&](GLuint texel, GLuint c) {
		const std::size_t at = (std::size_t(base + texel) * layout::CHANNELS + c) * 2;

		return GLuint(bands.bytes[at] | bands.bytes[at + 1] << 8);
	};
	const GLuint bandsY = layout::bandCount(s.bandIndirectY, s.bandMaxY, 0, channel);
	const GLuint bandsX = layout::bandCount(s.bandIndirectX, s.bandMaxX, layout::tableXStart(s.bandIndirectY), channel);
	const GLuint headers = layout::headerStart(s.bandIndirectX, s.bandIndirectY);
	const GLuint cells = s.bandCells ? layout::cellTableStart(s.bandIndirectX, s.bandIndirectY, bandsX, bandsY) : 0;
	const GLuint flags = (s.bandIndirectX ? 1u : 0u) | (s.bandIndirectY ? 2u : 0u) | (s.fillRule == slughorn::FillRule::EvenOdd ? 4u : 0u) | (s.windingOverlaps ? 8u : 0u);
	const slughorn::RayWalk walk = slughorn::rayWalk(s, atlas.getCurveTextureData(), bands);

	v = Vertex{{}, {}, {}, {s.bandScaleX, s.bandScaleY, s.bandOffsetX, s.bandOffsetY},
		{base, s.curveTexY * bands.width + s.curveTexX, s.bandMaxX | s.bandMaxY << 8 | cells << 16, flags | headers << 8 | bandsY << 16}, {}, {}, {},
		{s.frameX, s.frameY, s.frameSize, 0}, {walk.splitX, walk.splitY, walk.spanX, walk.spanY}};
}

// Writes opaque RGBA rows (row 0 at the bottom, as glReadPixels gives them) as a PNG.
void writePNG(const std::vector<unsigned char>& rgba, const std::string& path) {
	cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
	unsigned char* data = cairo_image_surface_get_data(surface);

	for(int row = 0; row < H; row++) {
		for(int col = 0; col < W; col++) {
			const unsigned char* p = &rgba[std::size_t((H - 1 - row) * W + col) * 4];

			reinterpret_cast<uint32_t*>(data + row * cairo_image_surface_get_stride(surface))[col] = uint32_t(p[3]) << 24 | uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2];
		}
	}

	cairo_surface_mark_dirty(surface);

	const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());

	cairo_surface_destroy(surface);

	if(status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + path + ": " + cairo_status_to_string(status));

	std::printf("wrote %s (%dx%d)\n", path.c_str(), W, H);
}

} // namespace

int main(int argc, char** argv) {
	std::string out = "out/slughorn-gl.png";
	std::string cpu;

	for(int i = 1; i < argc; i++) {
		if(std::string(argv[i]) == "--cpu" && i + 1 < argc) cpu = argv[++i];
		else if(argv[i][0] != '-') out = argv[i];
		else {
			std::fprintf(stderr, "usage: slughorn-gl [out.png] [--cpu ref.png]\n");

			return 2;
		}
	}

	try {
		// The atlas: glyph outlines from FreeType, text laid out by the Canvas in pixel units.
		slughorn::Atlas atlas;
		const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

		slughorn::freetype::loadAsciiFont(font, atlas);

		slughorn::canvas::Canvas canvas(atlas);

		canvas.text("Hello, slughorn!", 56_cv, slughorn::cv(W / 2), slughorn::cv(H / 2), {1.0f, 0.85f, 0.4f, 1}, slughorn::freetype::loadFontMetrics(font), slughorn::canvas::TextAnchorY::CapCenter,
			slughorn::canvas::TextAlignX::Center);

		const slughorn::CompositeShape text = canvas.finalize();

		atlas.build();
		createContext();

		const GLuint curves = uploadTexture(atlas.getCurveTextureData(), GL_RGBA32F, GL_RGBA, GL_FLOAT);
		const GLuint bands = uploadTexture(atlas.getBandTextureData(), GL_RGBA16UI, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT);
		const std::string defines = "#define OSGSLUG_WIDTH_SHIFT " + std::to_string(slughorn::layout::widthShift(atlas.getCurveTextureData().width)) +
			"\n#define OSGSLUG_INDIRECT\n#define OSGSLUG_CELLS\n#define OSGSLUG_OVERLAPS\n#define OSGSLUG_EVEN_ODD\n";
		const GLuint program = glCreateProgram();

		glAttachShader(program, compile(GL_VERTEX_SHADER, defines, {"slug_vertex.glsl", "slug_gl3.vert.glsl"}));
		glAttachShader(program, compile(GL_FRAGMENT_SHADER, defines, {"slug_coverage.glsl", "slug_fragment.glsl"}));
		glLinkProgram(program);

		GLint linked = 0;

		glGetProgramiv(program, GL_LINK_STATUS, &linked);

		if(!linked) throw std::runtime_error("the shaders do not link");

		// One quad per layer: the shape's em box grown by the layer's expand, placed by its
		// transform and scale; the shader dilates it by the pixel fringe.
		std::vector<Vertex> vertices;
		std::vector<GLuint> indices;

		for(std::size_t i = 0; i < text.layers.size(); i++) {
			const slughorn::Layer& layer = text.layers[i];
			const slughorn::Shape* shape = atlas.getShape(layer.key);

			if(!shape || shape->empty()) continue;

			Vertex v;

			shapeRecord(atlas, *shape, v);

			const float em[4] = {shape->bearingX - layer.expand, shape->bearingY - shape->height - layer.expand, shape->bearingX + shape->width + layer.expand, shape->bearingY + layer.expand};
			const auto first = GLuint(vertices.size());

			for(int corner = 0; corner < 4; corner++) {
				const float u = float(corner & 1);
				const float w = float(corner >> 1);
				const float emX = em[0] + (em[2] - em[0]) * u;
				const float emY = em[1] + (em[3] - em[1]) * w;
				const slughorn::Color& c = layer.color;

				shape->toLocal(emX, emY, v.em[0], v.em[1]);
				v.em[2] = u;
				v.em[3] = w;
				v.position[0] = layer.transform.x + emX * layer.scale;
				v.position[1] = layer.transform.y + emY * layer.scale;
				v.position[3] = float(i + 1);
				v.color[0] = c.r, v.color[1] = c.g, v.color[2] = c.b, v.color[3] = c.a;
				v.effectData[2] = layer.scale;
				vertices.push_back(v);
			}

			indices.insert(indices.end(), {first, first + 1, first + 2, first + 2, first + 1, first + 3});
		}

		GLuint vao = 0;
		GLuint buffers[2] = {};

		glGenVertexArrays(1, &vao);
		glBindVertexArray(vao);
		glGenBuffers(2, buffers);
		glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
		glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STATIC_DRAW);
		glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
		glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLuint)), indices.data(), GL_STATIC_DRAW);

		// Attribute locations 0-8 and 12, in Vertex order; shapeData is integer (no conversion).
		const GLuint locations[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12};

		for(GLuint k = 0; k < 10; k++) {
			const void* offset = reinterpret_cast<const void*>(std::uintptr_t(k * 16));

			glEnableVertexAttribArray(locations[k]);

			if(k == 4) glVertexAttribIPointer(locations[k], 4, GL_UNSIGNED_INT, sizeof(Vertex), offset);
			else glVertexAttribPointer(locations[k], 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), offset);
		}

		// 4. Draw: pixel units (an orthographic W x H window), premultiplied blending.
		const float mvp[16] = {2.0f / W, 0, 0, 0, 0, 2.0f / H, 0, 0, 0, 0, -1, 0, -1, -1, 0, 1};

		glUseProgram(program);
		glUniformMatrix4fv(glGetUniformLocation(program, "osg_ModelViewProjectionMatrix"), 1, GL_FALSE, mvp);
		glUniform2f(glGetUniformLocation(program, "osgSlug_viewportSize"), W, H);
		glUniform1i(glGetUniformLocation(program, "osgSlug_curveTexture"), 0);
		glUniform1i(glGetUniformLocation(program, "osgSlug_bandTexture"), 1);
		glActiveTexture(GL_TEXTURE0);
		glBindTexture(GL_TEXTURE_2D, curves);
		glActiveTexture(GL_TEXTURE1);
		glBindTexture(GL_TEXTURE_2D, bands);
		glViewport(0, 0, W, H);
		glClearColor(BG[0], BG[1], BG[2], 1);
		glClear(GL_COLOR_BUFFER_BIT);
		glEnable(GL_BLEND);
		glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
		glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);

		// 5. Read back and write the PNG.
		std::vector<unsigned char> pixels(std::size_t(W) * H * 4);

		glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());

		if(glGetError() != GL_NO_ERROR) throw std::runtime_error("an OpenGL call failed");

		writePNG(pixels, out);

		if(cpu.empty()) return 0;

		// The CPU renderer's image of the same layers on the same pixel grid (pixel units, top
		// row at y = H), blended over the background like the GPU's.
		const slughorn::render::ColorGrid grid = slughorn::render::renderComposite(atlas, text, slughorn::GridFrame{0, H, 1, W, H});

		for(int row = 0; row < H; row++) {
			for(int col = 0; col < W; col++) {
				const slughorn::Color& c = grid.at(uint32_t(row), uint32_t(col));
				const float over[4] = {c.r + BG[0] * (1 - c.a), c.g + BG[1] * (1 - c.a), c.b + BG[2] * (1 - c.a), 1};
				unsigned char* p = &pixels[std::size_t((H - 1 - row) * W + col) * 4];

				for(int k = 0; k < 4; k++) p[k] = static_cast<unsigned char>(std::lround(over[k] * 255.0f));
			}
		}

		writePNG(pixels, cpu);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "slughorn-gl: %s\n", e.what());

		return 1;
	}

	return 0;
}
