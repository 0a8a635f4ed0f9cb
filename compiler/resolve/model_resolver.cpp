#include "resolve/model_resolver.h"

#include "ir/limits.h"
#include "model_files/model_formats.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace orrery {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, separator))
        parts.push_back(part);
    return parts;
}

bool is_patch_primitive(const std::string& name) {
    return name == "patch" || name == "bezier";
}

// The .patch files in `dir`, sorted so that the choice does not depend on the file system.
std::vector<fs::path> patch_files_in(const fs::path& dir) {
    std::vector<fs::path> found;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir.empty() ? "." : dir, ec))
        if (entry.is_regular_file(ec) && entry.path().extension() == ".patch")
            found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    return found;
}

// A folder as a message names it: the current one is ".", never an empty name.
std::string shown(const fs::path& folder) {
    return folder.empty() ? std::string(".") : folder.string();
}

// What a model asks for: a primitive name and its parameters as the generator takes them.
struct Request {
    std::string primitive;
    std::vector<std::string> args;
    std::string describe() const {
        std::string out = primitive;
        for (const std::string& a : args)
            out += " " + a;
        return out;
    }
};

} // namespace

namespace {

// The folders a course name's .patch file is looked for in, in order: the model's own folder,
// the folder above it (the course keeps teapot.patch above its test folders), then each -I
// folder and the current directory.
std::vector<fs::path> patch_folders(const fs::path& name_folder,
                                    const std::string& referencing_file,
                                    const SearchPaths& search) {
    std::vector<fs::path> out;
    for (const std::string& folder : search_folders(referencing_file, search)) {
        fs::path dir = name_folder.empty() ? fs::path(folder) : fs::path(folder) / name_folder;
        if (dir.empty()) dir = ".";
        out.push_back(dir);
        if (out.size() == 1) {
            // "scene.xml" run from its own folder has the folder "."; the one above it is
            // found through the absolute path.
            std::error_code ec;
            out.push_back(fs::weakly_canonical(fs::absolute(dir, ec), ec).parent_path());
        }
    }
    return out;
}

} // namespace

Result<std::optional<PrimitiveSpec>> parse_course_model_name(const std::string& file_name,
                                                             const std::string& referencing_file,
                                                             const SearchPaths& search) {
    const std::optional<PrimitiveSpec> not_a_course_name;
    const fs::path path(file_name);
    if (path.extension() != ".3d") return not_a_course_name;
    std::vector<std::string> parts = split(path.stem().string(), '_');
    if (parts.size() < 2) return not_a_course_name;
    Request request{parts[0], std::vector<std::string>(parts.begin() + 1, parts.end())};

    const std::vector<fs::path> folders =
        patch_folders(path.parent_path(), referencing_file, search);
    if (is_patch_primitive(request.primitive) && request.args.size() == 1) {
        // bezier_10.3d names no patch file: use the one in the first folder that has any.
        for (const fs::path& where : folders) {
            std::vector<fs::path> patches = patch_files_in(where);
            if (patches.size() > 1)
                return Error{"several .patch files are in " + shown(where) +
                             "; name one with <model primitive=\"patch\" file=\"...\" "
                             "tessellation=\"N\"/>"};
            if (patches.size() == 1) {
                request.args.insert(request.args.begin(), patches[0].string());
                break;
            }
        }
        if (request.args.size() == 1) {
            std::string looked;
            for (const fs::path& f : folders)
                looked += (looked.empty() ? "" : ", ") + shown(f);
            return Error{"no .patch file for the Bezier model is in " + looked};
        }
    } else if (request.args.size() == 1 && primitive_parameters(request.primitive).empty()) {
        // teapot_10.3d: a patch file's name and a tessellation.
        fs::path patch;
        for (const fs::path& where : folders) {
            std::error_code ec;
            if (fs::is_regular_file(where / (request.primitive + ".patch"), ec)) {
                patch = where / (request.primitive + ".patch");
                break;
            }
        }
        if (patch.empty()) return not_a_course_name;
        request = {"patch", {patch.string(), request.args[0]}};
    }
    if (primitive_parameters(request.primitive).empty()) return not_a_course_name;
    Result<PrimitiveSpec> parsed = parse_primitive(request.primitive, request.args);
    if (!parsed) return parsed.error();
    return std::optional<PrimitiveSpec>(std::move(parsed).value());
}

namespace {

// A model's place in the scene: the file it was written in (index into Scene::files) and line.
struct Use {
    int file = 0;
    int line = 0;
};

// One resolution per distinct (referencing folder, name): the outcome, and the diagnostic
// that reported its failure, so later uses add their line to it instead of a new error.
// Several names can reach one unreadable file (a.3d, ./a.3d, ../a.3d from an included scene):
// those share one outcome too, so the file is one error.
struct Outcome {
    int mesh = -1;
    int diagnostic = -1;        // index into Diagnostics::items; -1 when none
    std::vector<Use> more_uses; // later models that hit the same failure
};

class Resolver {
  public:
    Resolver(const Scene& scene, const SearchPaths& search, Diagnostics& diagnostics)
        : scene_(scene), search_(search), diagnostics_(diagnostics) {}

    ResolvedModels run() {
        for (const Model& model : scene_.models)
            out_.model_mesh.push_back(model.primitive.empty() ? from_file(model)
                                                              : from_primitive(model));
        // "also used on lines ...": one error per unreadable name or file, naming every use.
        for (const Outcome& outcome : outcomes_)
            if (outcome.diagnostic >= 0 && !outcome.more_uses.empty())
                diagnostics_.items[outcome.diagnostic].message += also_used(outcome);
        return std::move(out_);
    }

  private:
    // " (also used on lines 3 and 4; line 7 of part.xml)": a line alone is one of the file the
    // error is reported in; the uses in other files (included scenes, or every use when the
    // error is in the model file itself) name theirs.
    std::string also_used(const Outcome& outcome) const {
        const std::string& reported_in = diagnostics_.items[outcome.diagnostic].file;
        std::vector<std::pair<int, std::vector<int>>> by_file; // in the order first met
        std::map<int, size_t> slot;
        for (const Use& use : outcome.more_uses) {
            const auto [at, added] = slot.emplace(use.file, by_file.size());
            if (added) by_file.push_back({use.file, {}});
            by_file[at->second].second.push_back(use.line);
        }
        std::string text;
        for (const auto& [file, lines] : by_file) {
            if (!text.empty()) text += "; ";
            text += lines.size() > 1 ? "lines " : "line ";
            for (size_t i = 0; i < lines.size(); ++i)
                text += (i == 0                  ? ""
                         : i + 1 == lines.size() ? " and "
                                                 : ", ") +
                        std::to_string(lines[i]);
            if (scene_.file_of(file) != reported_in) text += " of " + scene_.file_of(file);
        }
        return " (also used on " + text + ")";
    }

    int add_mesh(const std::string& key, MeshSource mesh, std::string format) {
        const int index = static_cast<int>(out_.meshes.size());
        out_.meshes.push_back(std::move(mesh));
        out_.keys.push_back(key);
        out_.formats.push_back(std::move(format));
        by_key_[key] = index;
        return index;
    }

    int fail(const std::string& file, int line, const std::string& message) {
        failure_diagnostic_ = static_cast<int>(diagnostics_.items.size());
        diagnostics_.error(file, line, message);
        return -1;
    }

    // A spec becomes a mesh once, and only within the size limit.
    int mesh_for_spec(const Model& model, const PrimitiveSpec& spec) {
        const std::string key = primitive_key(spec);
        if (auto found = by_key_.find(key); found != by_key_.end()) return found->second;
        const uint64_t triangles = primitive_triangle_count(spec);
        if (triangles > kMaxTrianglesPerMesh)
            return fail(scene_.file_of(model.source_file), model.line,
                        "<model> '" + key + "' would have " + std::to_string(triangles) +
                            " triangles, more than the " + std::to_string(kMaxTrianglesPerMesh) +
                            " orreryc allows in one mesh");
        if (spec.kind == PrimitiveKind::Patch) out_.inputs.push_back(spec.file);
        // Planned by tessellate_meshes, written by write_blob straight into the blob.
        return add_mesh(key, MeshSource{{}, spec}, "tessellated");
    }

    int from_primitive(const Model& model) {
        const std::string& written_in = scene_.file_of(model.source_file);
        // The extension: parameters by name, in the generator's order.
        Request request{model.primitive, {}};
        std::string error;
        for (const std::string& name : primitive_parameters(model.primitive)) {
            auto it = std::find_if(model.params.begin(), model.params.end(),
                                   [&](const auto& p) { return p.first == name; });
            if (it == model.params.end()) {
                error = "<model primitive=\"" + model.primitive + "\"> needs '" + name + "'";
                break;
            }
            if (name != "file") {
                request.args.push_back(it->second);
                continue;
            }
            const FoundFile patch = find_file(it->second, written_in, search_);
            if (!patch.found()) {
                out_.missing.insert(out_.missing.end(), patch.tried.begin(), patch.tried.end());
                error = "cannot find the patch file '" + it->second + "' (looked for " +
                        list_tried(patch) + ")";
                break;
            }
            note_found_elsewhere(model, "patch file", it->second, patch);
            request.args.push_back(patch.path);
        }
        if (error.empty()) {
            Result<PrimitiveSpec> spec = parse_primitive(request.primitive, request.args);
            if (spec) return mesh_for_spec(model, *spec);
            error = spec.error().what;
        }
        return fail(written_in, model.line, error);
    }

    void note_found_elsewhere(const Model& model, const std::string& what, const std::string& name,
                              const FoundFile& f) {
        report_found(diagnostics_, scene_.file_of(model.source_file), model.line, what, name, f);
    }

    int from_file(const Model& model) {
        const std::string& written_in = scene_.file_of(model.source_file);
        const std::string request = folder_of_file(model.source_file) + "\n" + model.file;
        const Use use{model.source_file, model.line};
        if (auto known = outcome_of_.find(request); known != outcome_of_.end()) {
            Outcome& outcome = outcomes_[known->second];
            if (outcome.mesh < 0) outcome.more_uses.push_back(use);
            return outcome.mesh;
        }
        failure_diagnostic_ = -1;
        shared_failure_ = kNone;
        failed_file_.clear();
        const int mesh = resolve_file(model, written_in);
        if (shared_failure_ != kNone) {
            // Another name of a file that already failed: a use of that error.
            outcomes_[shared_failure_].more_uses.push_back(use);
            outcome_of_[request] = shared_failure_;
            return -1;
        }
        outcome_of_[request] = outcomes_.size();
        if (!failed_file_.empty()) outcome_of_file_[failed_file_] = outcomes_.size();
        outcomes_.push_back({mesh, mesh < 0 ? failure_diagnostic_ : -1, {}});
        return mesh;
    }

    int resolve_file(const Model& model, const std::string& written_in) {
        // Found by its name alone only after the course names: a missing sphere_1_10_10.3d is
        // made, not looked for all over the project.
        const FoundFile where = find_file(model.file, written_in, search_, false);
        if (where.found()) {
            // A file of this name, created beside the scene later, would take its place.
            for (int i = 0; i < where.place; ++i)
                out_.missing.push_back(where.tried[i]);
            note_found_elsewhere(model, "model", model.file, where);
            return read_file(model, where.path);
        }
        // A file of this name, created later, would take the place of the course name.
        out_.missing.insert(out_.missing.end(), where.tried.begin(), where.tried.end());
        Result<std::optional<PrimitiveSpec>> course =
            parse_course_model_name(model.file, written_in, search_);
        if (!course)
            return fail(
                written_in, model.line,
                "model '" + model.file +
                    "' is not a file, and as a course name it is wrong: " + course.error().what);
        if (*course) return mesh_for_spec(model, **course);
        const FoundFile guess = find_by_name(model.file, written_in, where);
        if (guess.found()) {
            note_found_elsewhere(model, "model", model.file, guess);
            return read_file(model, guess.path);
        }
        return fail(written_in, model.line,
                    "cannot find '" + model.file + "' (looked for " + list_tried(where) +
                        "; a course name such as sphere_1_10_10.3d or box_2_3.3d is made "
                        "automatically; add -I DIR to look in another folder)");
    }

    int read_file(const Model& model, const std::string& path) {
        std::error_code ec;
        const std::string key = "file " + fs::weakly_canonical(path, ec).string();
        if (auto found = by_key_.find(key); found != by_key_.end()) return found->second;
        if (auto failed = outcome_of_file_.find(key); failed != outcome_of_file_.end()) {
            shared_failure_ = failed->second;
            return -1;
        }
        out_.inputs.push_back(path);
        // Until it has a mesh, this file is a failure that other names of it share.
        failed_file_ = key;
        std::string text;
        uint64_t size = 0;
        const FileRead read = read_file_within(path, kMaxModelFileBytes, text, size);
        if (read != FileRead::Ok)
            return fail(scene_.file_of(model.source_file), model.line,
                        "model '" + model.file + "': " +
                            (read == FileRead::TooLarge
                                 ? too_large_text(("the model file " + path).c_str(), size,
                                                  kMaxModelFileBytes)
                                 : "cannot read " + path));
        // By content, whatever the extension: students' generators write many formats.
        Result<ModelFile> parsed = read_model_text(text);
        if (!parsed)
            return fail(path, parsed.error().line,
                        parsed.error().what + " (model '" + model.file + "', " +
                            scene_.file_of(model.source_file) + " line " +
                            std::to_string(model.line) + ")");
        failed_file_.clear();
        // What the reader repaired (normals that were NaN, ...): a warning at its line.
        for (const ReadWarning& warning : parsed->warnings)
            diagnostics_.warning(path, warning.line, warning.what);
        std::string format = model_format_name(parsed->format);
        if (!parsed->note.empty()) format += "; " + parsed->note;
        return add_mesh(key, MeshSource{std::move(parsed->mesh), std::nullopt}, format);
    }

    // The folder of scene file `index`, worked out once per file, not once per model.
    const std::string& folder_of_file(int index) {
        if (folders_.empty())
            for (size_t f = 0; f < std::max<size_t>(scene_.files.size(), 1); ++f)
                folders_.push_back(folder_of(scene_.file_of(static_cast<int>(f))));
        return folders_[index >= 0 && size_t(index) < folders_.size() ? index : 0];
    }

    const Scene& scene_;
    std::vector<std::string> folders_;
    const SearchPaths& search_;
    Diagnostics& diagnostics_;
    ResolvedModels out_;
    std::map<std::string, int> by_key_;
    static constexpr size_t kNone = static_cast<size_t>(-1);
    std::vector<Outcome> outcomes_;
    std::map<std::string, size_t> outcome_of_;      // request (folder, name) -> outcomes_ index
    std::map<std::string, size_t> outcome_of_file_; // unreadable file's key -> outcomes_ index
    int failure_diagnostic_ = -1;
    // Set by read_file for the request being resolved: the key of the file that failed to
    // read, or the outcome of a file that had already failed under another name.
    std::string failed_file_;
    size_t shared_failure_ = kNone;
};

} // namespace

ResolvedModels resolve_models(const Scene& scene, const SearchPaths& search,
                              Diagnostics& diagnostics) {
    return Resolver(scene, search, diagnostics).run();
}

} // namespace orrery
