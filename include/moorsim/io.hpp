// moorsim: readers of input decks. Every error is an InputError whose what() is "file:line:
// message".
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "moorsim/dynamics_options.hpp"
#include "moorsim/model.hpp"
#include "moorsim/platform.hpp"
#include "moorsim/statics.hpp"

namespace moorsim {

struct SeaStateFile;  // moorsim/water_kinematics.hpp

/// Environment values that decks may leave out (MAP decks carry no depth, gravity or density).
struct ReadOptions {
  std::optional<double> depth;          ///< water depth, m; overrides the deck's
  std::optional<double> gravity;        ///< m/s^2; default 9.80665 unless the deck gives one
  std::optional<double> water_density;  ///< kg/m^3; default 1025 unless the deck gives one
  /// The OpenFAST SeaState file beside the deck (a MoorDyn driver's SeaStateFile): the hybrid
  /// modes of a WaterKin file (and WaterKin SEASTATE) take their waves and current from it. Empty:
  /// none, and those modes are refused.
  std::shared_ptr<const SeaStateFile> seastate;
};

/// A deck turned into a validated model and the solver settings it asked for.
struct Deck {
  System system;
  StaticsOptions statics;
  std::string format;  ///< "map" or "moordyn"
  /// MAP's REF_POSITION: the world point MAP takes vessel moments about, m (zero unless the deck
  /// sets it). moorsim takes them about the vessel reference point (the vessel-frame origin, at the
  /// pose translation t); MAP's moment is moorsim's plus (t - reference_position) x (total force).
  /// Vessel point positions are not shifted by it.
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
  /// MoorDyn decks: the dynamic settings of the OPTIONS section and the requested output channels.
  DynamicsOptions dynamics;
  std::vector<OutputChannel> outputs;
  /// MoorDyn options moorsim reads but does not apply yet, as (MoorDyn's name, value) in deck
  /// order: the seabed friction settings FrictionCoefficient, FricDamp, StatDynFricScale and
  /// MoorDyn-F's MU_KT, MU_KA, MC, CV.
  std::vector<std::pair<std::string, double>> extra_options;
};

/// Reads a MAP (MAP++) input deck: LINE DICTIONARY, NODE PROPERTIES, LINE PROPERTIES, SOLVER
/// OPTIONS.
Deck read_map_deck(const std::string& path, const ReadOptions& options = {});
/// Parses MAP deck text; `name` stands for the file in messages.
Deck parse_map_deck(std::string_view text, const std::string& name,
                    const ReadOptions& options = {});

/// Reads a MoorDyn deck of any layout: the current (v2) one, the older OpenFAST MoorDyn-F one (LINE
/// DICTIONARY / NODE PROPERTIES / LINE PROPERTIES, coefficients Can Cat Cdn Cdt) and the first
/// generation's; each table's column order is taken from its column-name row. Fills the system,
/// `dynamics` (OPTIONS), `outputs` (OUTPUTS) and `extra_options`; options moorsim does not apply
/// become warnings. The water depth is ReadOptions::depth, else the deck's WtrDpth, else an error;
/// ReadOptions::gravity and water_density override the deck's g and rho too. An EA given as a file
/// name is read (relative to the deck's folder) into LineType::tension_curve. Throws InputError
/// "file:line: message" for a malformed row, and for rods, bodies and the other MoorDyn features
/// moorsim does not support yet.
Deck read_moordyn_deck(const std::string& path, const ReadOptions& options = {});
/// Parses MoorDyn deck text; `name` stands for the file in messages, and its folder is where
/// tension-strain files are looked for.
Deck parse_moordyn_deck(std::string_view text, const std::string& name,
                        const ReadOptions& options = {});

/// The dynamics settings by their MoorDyn OPTIONS names, ASCII case-insensitive: dtM
/// (DynamicsOptions::set_mooring_step: 0 asks for automatic steps), TmaxIC (ic_max_time), dtIC
/// (ic_check_interval), CdScaleIC (ic_drag_scale), threshIC (ic_threshold) and, to read only,
/// dtOut (output_interval). What the C API's moorsim_dynamics_set_option / _get_option and
/// Python's System.with_dynamics use. Throws InputError naming the known options for another
/// name; a value set is checked by DynamicsOptions::validate(), not here.
void set_moordyn_option(DynamicsOptions& options, std::string_view name, double value);
double moordyn_option(const DynamicsOptions& options, std::string_view name);
/// `text` with the dynamics settings' names (DynamicsOptions::time_step, ...), which the library's
/// messages use, replaced by the MoorDyn options that set them in a deck (dtM, ...): what the
/// front ends that read decks (the CLI, the C API, Python, the drop-in) show their users.
std::string with_moordyn_names(std::string text);

/// Reads a gridded seabed in MoorDyn's SeafloorFile layout (see src/io/bathymetry.cpp); InputError
/// at file:line.
std::shared_ptr<const SeabedGrid> read_seabed_grid(const std::string& path);
/// Parses seabed grid text; `name` stands for the file in messages.
std::shared_ptr<const SeabedGrid> parse_seabed_grid(std::string_view text, const std::string& name);

/// Reads the body file of a platform equilibrium (`moorsim statics --body`; the layout is in
/// src/io/body_file.cpp and docs/user-guide.md): the RigidBody it gives, validated. InputError at
/// file:line.
RigidBody read_rigid_body(const std::string& path);
/// Parses body file text; `name` stands for the file in messages.
RigidBody parse_rigid_body(std::string_view text, const std::string& name);

/// The name in `names` closest to `word` in edit distance (insertions, deletions, substitutions
/// and swaps of adjacent characters, ignoring ASCII case),
/// when it is near enough to be a misspelling of it: at most 2 edits, at most a third of `word`'s
/// length (but 1 for words of 1 to 5 characters) and fewer than its length. "" when none is; ties
/// go to the first name. For "did you mean" hints (the deck readers' and the CLI's).
std::string closest_name(std::string_view word, const std::vector<std::string>& names);

/// The layout of a deck: Auto recognises it from the content (detect_deck_format()).
enum class DeckFormat { Auto, Map, MoorDyn };

/// The format a name selects, ASCII case-insensitive: "auto", "map" or "moordyn" (how the bindings
/// and the CLI spell DeckFormat); std::nullopt for any other name.
std::optional<DeckFormat> deck_format_from_name(std::string_view name);

/// Recognises a deck's format (Map or MoorDyn, never Auto) from the whole set of its section names
/// (rule lines "--- NAME ---"). A section only MoorDyn has (LINE TYPES, POINTS, CONNECTION
/// PROPERTIES, LINES, OPTIONS, OUTPUTS, RODS, BODIES, ...) makes it a MoorDyn deck; a deck whose
/// sections are all MAP's (LINE DICTIONARY, NODE PROPERTIES, LINE PROPERTIES, SOLVER OPTIONS),
/// which MoorDyn's older layout shares, is told apart by its column names (MAP's CB in the line
/// dictionary; MoorDyn's Can/Cat there or CdA in the node table), then by a title line naming
/// MoorDyn, else it is MAP. Throws InputError "name:line: ..." for an empty or binary text, for a
/// mixed deck (one table under a MAP and a MoorDyn name, as NODE PROPERTIES and POINTS, or MAP's
/// line-dictionary columns with a section only MoorDyn has) and for a text with neither; the
/// message lists the sections found.
DeckFormat detect_deck_format(std::string_view text, const std::string& name);

/// Parses deck text of `format` (Auto: detect_deck_format()) with the matching reader; `name`
/// stands for the file in messages ("name:line: ...") and, for MoorDyn decks, its folder is where
/// tension-strain files are looked for.
Deck parse_deck(std::string_view text, const std::string& name,
                DeckFormat format = DeckFormat::Auto, const ReadOptions& options = {});
/// Reads a deck file of `format` (Auto: recognised from its content), as parse_deck().
Deck read_deck(const std::string& path, DeckFormat format, const ReadOptions& options = {});
/// Reads any supported deck, recognising the format from its content.
Deck read_deck(const std::string& path, const ReadOptions& options = {});

/// The output channels of a run of `deck`: those its OUTPUTS section asks for, or, when it asks for
/// none, FAIRTEN<id> and ANCHTEN<id> of every line (the one default of the CLI, the C API and the
/// Python bindings).
std::vector<OutputChannel> output_channels(const Deck& deck);
/// The header name MoorDyn writes for a channel name: upper case, with the older point prefixes
/// Con, Connect and Point written P (Con4Fx is written P4FX).
std::string channel_header_name(const std::string& name);

/// Writes `system` as a MoorDyn v2 deck (LINE TYPES, POINTS, LINES, OPTIONS and, when `outputs`
/// is not empty, OUTPUTS) with the dynamic settings of `dynamics` in OPTIONS, which
/// read_moordyn_deck() reads back to the same system and settings: numbers are written as the
/// shortest text that reads back as the same double. What MoorDyn v2 has no column for is written
/// in moorsim's extensions: a CB column in LINE TYPES (seabed friction, when a type has one), the
/// older POINTS layout with FX FY FZ (when a point carries an external force), a LINE ENDS section
/// (clamped ends). Not written: MAP's output flags, the source locations and warnings, and the
/// settings no deck carries (DynamicsOptions::moordyn_straight_start, moordyn_rigid_bodies,
/// auto_step_safety,
/// step_tolerance, the Newton settings, time_step when auto_time_step is on, rho_infinity unless
/// the scheme is GenAlpha) and a pinned end's direction (a clamped one's is read back normalised).
/// Validates both and throws InputError naming the item for what has no deck form: a line type with
/// a tension curve (its file goes beside the deck: use the path overload), MAP's linear_spring and
/// omit_contact flags, a current profile, a sloped or gridded seabed, a diameter of 0, a name that
/// is not one word; Error when the stream fails.
void write_moordyn_deck(const System& system, const DynamicsOptions& dynamics, std::ostream& out,
                        const std::vector<OutputChannel>& outputs = {});
/// Writes the deck to the file `path` (replaced), and the tension curve of each line type with one
/// to `<deck stem>_<type name>_ea.txt` beside it, which the deck names. Throws as above, and Error
/// naming a file that cannot be written.
void write_moordyn_deck(const System& system, const DynamicsOptions& dynamics,
                        const std::string& path, const std::vector<OutputChannel>& outputs = {});
/// Writes a deck's system, dynamic settings and output channels to `path`, as above.
void write_moordyn_deck(const Deck& deck, const std::string& path);

}  // namespace moorsim
