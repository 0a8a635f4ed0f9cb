// texgen: the project's procedural textures for the solar-system demo (no downloaded images).
//
//   texgen OUTDIR [--size WIDTH]      writes sun.png, mercury.png, ..., ring.png, starfield.png
//
// Every body is sampled as 3-D noise on the unit sphere (stb_perlin), so the equirectangular
// images wrap without a seam and do not pinch at the poles. The starfield is the sky's
// equirectangular panorama (4 × WIDTH wide), stars placed on the sphere and drawn round at any
// latitude. Output is deterministic: the same command writes the same bytes.
#include "cli.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#define STB_PERLIN_IMPLEMENTATION
#include <stb_perlin.h> // only texgen uses it
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
#include <stb_image_write.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iostream>
#include <random>
#include <vector>

namespace {

using Colour = glm::vec3; // 0..1
// A body's surface: colour at a unit direction (y up) and its latitude in [-π/2, π/2].
using Surface = std::function<Colour(const glm::vec3& dir, float latitude)>;

float fbm(const glm::vec3& p, int octaves = 6) {
    return stb_perlin_fbm_noise3(p.x, p.y, p.z, 2.0f, 0.5f, octaves);
}

float turbulence(const glm::vec3& p, int octaves = 6) {
    return stb_perlin_turbulence_noise3(p.x, p.y, p.z, 2.0f, 0.5f, octaves);
}

Colour mix(const Colour& a, const Colour& b, float t) {
    return a + (b - a) * glm::clamp(t, 0.0f, 1.0f);
}

// Craters as dark floors with bright rims, at fixed pseudo-random places.
struct Craters {
    std::vector<glm::vec3> centres;
    std::vector<float> radii; // radians
    Craters(unsigned seed, int count) {
        std::mt19937 rng(seed);
        std::normal_distribution<float> gauss(0.0f, 1.0f);
        std::uniform_real_distribution<float> size(0.0f, 1.0f);
        for (int i = 0; i < count; ++i) {
            centres.push_back(glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng))));
            const float s = size(rng);
            radii.push_back(0.02f + 0.12f * s * s * s);
        }
    }
    // −1 (crater floor) .. +1 (rim), 0 elsewhere.
    float relief(const glm::vec3& dir) const {
        float r = 0.0f;
        for (size_t i = 0; i < centres.size(); ++i) {
            const float d =
                std::acos(glm::clamp(glm::dot(dir, centres[i]), -1.0f, 1.0f)) / radii[i];
            if (d < 0.8f)
                r = std::min(r, -0.6f * (1.0f - d * d));
            else if (d < 1.2f)
                r = std::max(r, 0.5f * (1.0f - std::abs(d - 1.0f) / 0.2f));
        }
        return r;
    }
};

// Bands of colour by latitude, bent by noise, for the gas giants.
Surface banded(std::vector<Colour> palette, float band_count, float warp, float seed) {
    return [=](const glm::vec3& dir, float latitude) {
        const float bend = warp * fbm(dir * 3.0f + glm::vec3(seed), 5);
        float t = (std::sin(latitude * band_count + bend * 6.0f) * 0.5f + 0.5f);
        t = glm::clamp(t + 0.15f * fbm(dir * 12.0f + glm::vec3(seed), 4), 0.0f, 0.999f);
        const float scaled = t * static_cast<float>(palette.size() - 1);
        const size_t i = static_cast<size_t>(scaled);
        return mix(palette[i], palette[std::min(i + 1, palette.size() - 1)], scaled - i);
    };
}

Surface rocky(Colour low, Colour high, unsigned seed, int crater_count) {
    const Craters craters(seed, crater_count);
    return [=](const glm::vec3& dir, float) {
        const float n = 0.5f + 0.5f * fbm(dir * 4.0f + glm::vec3(float(seed)), 7);
        const float relief = craters.relief(dir);
        return glm::clamp(mix(low, high, n) * (1.0f + 0.45f * relief), 0.0f, 1.0f);
    };
}

Colour earth(const glm::vec3& dir, float latitude) {
    const float height = fbm(dir * 1.4f + glm::vec3(11.0f), 8);
    const float polar = std::abs(latitude) / (0.5f * float(M_PI));
    Colour c;
    if (height < 0.02f) {
        c = mix(Colour(0.02f, 0.10f, 0.35f), Colour(0.08f, 0.30f, 0.60f), (height + 0.5f) * 1.6f);
    } else {
        const float dry = 0.5f + 0.5f * fbm(dir * 5.0f + glm::vec3(3.0f), 5);
        c = mix(Colour(0.12f, 0.40f, 0.12f), Colour(0.55f, 0.45f, 0.25f), dry * (1.2f - polar));
    }
    if (polar > 0.78f + 0.05f * fbm(dir * 8.0f, 3)) c = Colour(0.92f, 0.95f, 0.98f);
    const float cloud =
        glm::clamp(turbulence(dir * 2.5f + glm::vec3(7.0f), 6) * 1.8f - 0.85f, 0.0f, 1.0f);
    return mix(c, Colour(1.0f), cloud * 0.85f);
}

Colour sun(const glm::vec3& dir, float) {
    const float t = turbulence(dir * 6.0f, 7);
    return mix(Colour(1.0f, 0.55f, 0.05f), Colour(1.0f, 0.95f, 0.55f), t * 1.4f);
}

Colour mars(const glm::vec3& dir, float latitude) {
    const float n = 0.5f + 0.5f * fbm(dir * 3.0f + glm::vec3(5.0f), 7);
    Colour c = mix(Colour(0.35f, 0.12f, 0.05f), Colour(0.80f, 0.40f, 0.18f), n);
    if (std::abs(latitude) > 1.32f) c = Colour(0.95f, 0.92f, 0.90f);
    return c;
}

Colour venus(const glm::vec3& dir, float) {
    const float t = turbulence(dir * 2.5f + glm::vec3(2.0f), 6);
    return mix(Colour(0.75f, 0.60f, 0.35f), Colour(0.98f, 0.90f, 0.70f), t * 1.3f);
}

Colour ice(const glm::vec3& dir, float) {
    const float n = 0.5f + 0.5f * fbm(dir * 6.0f + glm::vec3(9.0f), 6);
    return mix(Colour(0.55f, 0.70f, 0.85f), Colour(0.95f, 0.98f, 1.0f), n);
}

bool write(const std::filesystem::path& path, int width, int height, const Surface& surface) {
    std::vector<uint8_t> rgb(size_t(width) * height * 3);
    for (int y = 0; y < height; ++y) {
        // Row 0 is the image's top: the north pole.
        const float latitude = float(M_PI) * (0.5f - (y + 0.5f) / height);
        for (int x = 0; x < width; ++x) {
            // u = 0 faces +Z and u grows towards +X, as the sphere primitive maps it.
            const float longitude = 2.0f * float(M_PI) * (x + 0.5f) / width;
            const glm::vec3 dir(std::cos(latitude) * std::sin(longitude), std::sin(latitude),
                                std::cos(latitude) * std::cos(longitude));
            const Colour c = glm::clamp(surface(dir, latitude), 0.0f, 1.0f);
            for (int k = 0; k < 3; ++k)
                rgb[(size_t(y) * width + x) * 3 + k] = static_cast<uint8_t>(c[k] * 255.0f + 0.5f);
        }
    }
    return stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3) != 0;
}

// Saturn's rings: one row per radius, from the inner edge (u = 0) to the outer; the ring
// primitive maps u across the ring.
bool write_ring(const std::filesystem::path& path, int width) {
    const int height = 4;
    std::vector<uint8_t> rgb(size_t(width) * height * 3);
    for (int x = 0; x < width; ++x) {
        const float r = (x + 0.5f) / width;
        float density = 0.55f + 0.45f * stb_perlin_noise3(r * 40.0f, 0.5f, 0.5f, 0, 0, 0);
        if (r > 0.62f && r < 0.67f) density *= 0.08f; // the Cassini division
        if (r < 0.12f) density *= r / 0.12f;
        const Colour c = Colour(0.85f, 0.75f, 0.58f) * glm::clamp(density, 0.0f, 1.0f);
        for (int y = 0; y < height; ++y)
            for (int k = 0; k < 3; ++k)
                rgb[(size_t(y) * width + x) * 3 + k] = static_cast<uint8_t>(c[k] * 255.0f + 0.5f);
    }
    return stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3) != 0;
}

// The sky's panorama as orreryc reads an equirectangular <skybox>: the middle column looks
// along -Z, +X a quarter of the width to its right, the top row straight up.
glm::vec3 sky_direction(float column, float row, int width, int height) {
    const float longitude = 2.0f * float(M_PI) * (column / width - 0.5f);
    const float latitude = float(M_PI) * (0.5f - row / height);
    return {std::cos(latitude) * std::sin(longitude), std::sin(latitude),
            -std::cos(latitude) * std::cos(longitude)};
}

// Stars: a few thousand points on the sphere, most faint and a few bright, white, blue-white or
// orange, each a small Gaussian splat measured as an angle so that it stays round near the
// poles; under them a faint, mottled band of the Milky Way. Mostly black, so the PNG is small.
bool write_starfield(const std::filesystem::path& path, int width) {
    const int height = width / 2;
    std::vector<Colour> sky(size_t(width) * height, Colour(0.0f));
    const float pixel_angle = 2.0f * float(M_PI) / width;

    const glm::vec3 galactic_pole = glm::normalize(glm::vec3(0.35f, 1.0f, 0.45f));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const glm::vec3 d = sky_direction(x + 0.5f, y + 0.5f, width, height);
            const float off_plane = glm::dot(d, galactic_pole);
            const float band = std::exp(-off_plane * off_plane / (2.0f * 0.10f * 0.10f));
            const float mottle =
                glm::clamp(0.55f + 0.9f * fbm(d * 5.0f + glm::vec3(21.0f), 3), 0.0f, 1.0f);
            sky[size_t(y) * width + x] = Colour(0.075f, 0.07f, 0.09f) * band * mottle;
        }
    }

    std::mt19937 rng(20240901u);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const Colour tints[] = {
        {1.0f, 1.0f, 1.0f}, {0.75f, 0.85f, 1.0f}, {1.0f, 0.85f, 0.6f}, {1.0f, 0.95f, 0.85f}};
    const int count = width * 2;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 star = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        const float magnitude = unit(rng);
        const float brightness = 0.15f + 0.85f * std::pow(magnitude, 8.0f);
        const float sigma = (0.4f + 0.5f * std::pow(magnitude, 12.0f)) * pixel_angle;
        const Colour tint = tints[static_cast<size_t>(unit(rng) * 4.0f) % 4];
        // The star's pixel, and a window of 4 sigma around it, wider near the poles.
        const float longitude = std::atan2(star.x, -star.z);
        const float latitude = std::asin(glm::clamp(star.y, -1.0f, 1.0f));
        const float cx = (longitude / (2.0f * float(M_PI)) + 0.5f) * width;
        const float cy = (0.5f - latitude / float(M_PI)) * height;
        const int reach = static_cast<int>(std::ceil(4.0f * sigma / pixel_angle));
        const int reach_x = std::min(
            width / 2, static_cast<int>(std::ceil(reach / std::max(std::cos(latitude), 0.02f))));
        for (int y = int(cy) - reach; y <= int(cy) + reach; ++y) {
            if (y < 0 || y >= height) continue;
            for (int x = int(cx) - reach_x; x <= int(cx) + reach_x; ++x) {
                const int wrapped = ((x % width) + width) % width;
                const glm::vec3 d = sky_direction(x + 0.5f, y + 0.5f, width, height);
                const float angle = std::acos(glm::clamp(glm::dot(d, star), -1.0f, 1.0f));
                const float glow = brightness * std::exp(-angle * angle / (2.0f * sigma * sigma));
                if (glow < 1.0f / 512.0f) continue;
                sky[size_t(y) * width + wrapped] += tint * glow;
            }
        }
    }

    std::vector<uint8_t> rgb(size_t(width) * height * 3);
    for (size_t i = 0; i < sky.size(); ++i) {
        const Colour c = glm::clamp(sky[i], 0.0f, 1.0f);
        for (int k = 0; k < 3; ++k)
            rgb[i * 3 + k] = static_cast<uint8_t>(c[k] * 255.0f + 0.5f);
    }
    return stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3) != 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"texgen: writes the solar-system demo's procedural textures"};
    app.set_version_flag("--version", "texgen " ORRERY_VERSION);
    std::string out_dir;
    int size = 512;
    app.add_option("outdir", out_dir, "folder to write the PNGs into")->required();
    app.add_option("--size", size, "width of the planet maps (height is half)")
        ->check(CLI::Range(16, 8192));
    if (int status = orrery::parse_command_line(app, argc, argv); status >= 0) return status;

    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    const std::filesystem::path dir(out_dir);
    const int w = size, h = size / 2, small_w = std::max(16, size / 2), small_h = small_w / 2;
    struct Job {
        const char* name;
        bool small;
        Surface surface;
    };
    const std::vector<Job> jobs = {
        {"sun.png", false, sun},
        {"mercury.png", true, rocky({0.30f, 0.28f, 0.26f}, {0.65f, 0.62f, 0.58f}, 1, 90)},
        {"venus.png", false, venus},
        {"earth.png", false, earth},
        {"moon.png", true, rocky({0.35f, 0.35f, 0.35f}, {0.75f, 0.75f, 0.72f}, 2, 70)},
        {"mars.png", false, mars},
        {"jupiter.png", false,
         banded({{0.55f, 0.40f, 0.30f},
                 {0.85f, 0.75f, 0.62f},
                 {0.95f, 0.90f, 0.82f},
                 {0.70f, 0.50f, 0.35f}},
                9.0f, 0.5f, 1.0f)},
        {"saturn.png", false,
         banded({{0.75f, 0.65f, 0.45f}, {0.90f, 0.82f, 0.62f}, {0.82f, 0.72f, 0.52f}}, 12.0f, 0.25f,
                2.0f)},
        {"uranus.png", true,
         banded({{0.55f, 0.80f, 0.85f}, {0.62f, 0.86f, 0.90f}}, 6.0f, 0.1f, 3.0f)},
        {"neptune.png", true,
         banded({{0.15f, 0.30f, 0.75f}, {0.25f, 0.45f, 0.90f}, {0.18f, 0.35f, 0.80f}}, 7.0f, 0.3f,
                4.0f)},
        {"rock.png", true, rocky({0.25f, 0.22f, 0.20f}, {0.55f, 0.50f, 0.45f}, 3, 40)},
        {"comet.png", true, ice},
    };
    for (const Job& job : jobs) {
        if (!write(dir / job.name, job.small ? small_w : w, job.small ? small_h : h, job.surface)) {
            std::cerr << orrery::error_message((dir / job.name).string(), "cannot write the PNG")
                      << "\n";
            return orrery::kExitBadInput;
        }
    }
    if (!write_ring(dir / "ring.png", 256)) {
        std::cerr << orrery::error_message((dir / "ring.png").string(), "cannot write the PNG")
                  << "\n";
        return orrery::kExitBadInput;
    }
    // The sky: 2048×1024 at the default size, resampled by orreryc into six 512² cube faces.
    if (!write_starfield(dir / "starfield.png", 4 * size)) {
        std::cerr << orrery::error_message((dir / "starfield.png").string(), "cannot write the PNG")
                  << "\n";
        return orrery::kExitBadInput;
    }
    return orrery::kExitOk;
}
