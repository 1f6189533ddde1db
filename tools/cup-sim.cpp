// cup-sim: the ball-in-a-cup environment (doc/design.md §5, §7). Cup trajectories
// (t,x,z) in, one outcome row per trajectory out; --plan writes the paper's
// two demonstration swings instead. --physics mujoco: the 3-D MuJoCo cup
// (cup_mujoco.hpp) and its own demonstrations.
#include "common/cli.hpp"
#include "common/world_options.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/world/cup.hpp"
#include "dmptk/world/cup_mujoco.hpp"
#include "dmptk/world/outcome.hpp"
#include "dmptk/world/pictures.hpp"

#include <getopt.h>

#include <cstdio>

namespace {

const char* help = R"(Usage: cup-sim [OPTIONS] [FILE]
       cup-sim --plan short|long [OPTIONS]
Swing a ball on a string into a cup that follows each trajectory (columns
t,x,z: the rim's centre in a vertical plane, m) of FILE or standard input, and
write one outcome row per trajectory, flushed as soon as it is known: caught,
the signed horizontal miss where the ball comes down through the rim height
(negative: too short, positive: too long), the closest approach to the cup's
centre and the time of the miss (with --physics mujoco also the tracking
error, the fraction of force-limited steps, the string's stretch and the
ball's speed relative to the cup at the end).

  -L, --rope L             string length in m (default 0.37)
      --restitution E      of the ball on the cup's walls (default 0.3)
      --step H             integration step in s (default 0.0005)
      --trace FILE         also write the ball's path, one table per trajectory
                           (t, cup.x, cup.z, ball.x, ball.z every 10 steps:
                           5 ms by default; mujoco: also ball.y), to FILE
                           (not standard output)
      --plan SWING         write a demonstration swing instead: short or long
                           (the same strategy, falling short or going long;
                           with --physics mujoco the dynamic world's own)
      --stroke T           write the dynamic world's swing of stroke time T s
                           instead (the family of --physics mujoco --plan)
      --render FILE        also draw the swings into the PNG file FILE: one
                           row of frames per trajectory (at most 16), evenly
                           spaced over it; the cup (the 2-D profile turned
                           about its axis; mujoco: its capsules), the ball,
                           the string drawn straight
      --frames N           frames per swing, 1 to 64 (default 6)
      --frame-size WxH     pixels of one frame (default 320x240)
      --view AZ,EL[,D,X,Y,Z]
                           the camera's azimuth and elevation in degrees
                           (default 90, -8: facing the plane of the swing),
                           placed to show everything; with D, X, Y, Z: at
                           distance D m from the point (X,Y,Z) it looks at
Physics:
      --physics WORLD      kinematic (default): the 2-D model; mujoco:
                           a 3-D cup of capsules and a ball on a string
                           (a tendon) in MuJoCo, the cup moved by
                           force-limited motors tracking the trajectory
      --force-limit F      with mujoco: each motor's force limit, N (default 30)
      --bandwidth W        with mujoco: the tracking bandwidth, rad/s
                           (default 60)

  -o, --output FILE        write to FILE (atomically) instead of standard output
      --binary             write binary tables (--plan)
  -q, --quiet              (accepted for symmetry; cup-sim prints nothing else)
  -h, --help               show this help and exit
  -V, --version            show the version and exit

See cup-sim(1) and dmptk-table(5).
)";

}  // namespace

int main(int argc, char** argv) {
  return dmptk::cli::run("cup-sim", [&] {
    using namespace dmptk;
    CupWorld world;
    std::string output = "-", trace_path;
    MujocoCupWorld dynamic;
    int plan = -1, physics = 0;
    double stroke_time = 0;
    bool step_given = false, restitution_given = false, dynamic_given = false;
    TableFormat format = TableFormat::text;
    cli::Render render;
    enum {
      restitution = 256,
      step,
      trace,
      plan_opt,
      binary,
      render_opt,
      frames,
      frame_size,
      view,
      physics_opt,
      force,
      bandwidth,
      stroke
    };
    const option longs[] = {{"rope", required_argument, nullptr, 'L'},
                            {"restitution", required_argument, nullptr, restitution},
                            {"step", required_argument, nullptr, step},
                            {"trace", required_argument, nullptr, trace},
                            {"plan", required_argument, nullptr, plan_opt},
                            {"render", required_argument, nullptr, render_opt},
                            {"frames", required_argument, nullptr, frames},
                            {"frame-size", required_argument, nullptr, frame_size},
                            {"view", required_argument, nullptr, view},
                            {"stroke", required_argument, nullptr, stroke},
                            {"physics", required_argument, nullptr, physics_opt},
                            {"force-limit", required_argument, nullptr, force},
                            {"bandwidth", required_argument, nullptr, bandwidth},
                            {"output", required_argument, nullptr, 'o'},
                            {"binary", no_argument, nullptr, binary},
                            {"quiet", no_argument, nullptr, 'q'},
                            {"help", no_argument, nullptr, 'h'},
                            {"version", no_argument, nullptr, 'V'},
                            {nullptr, 0, nullptr, 0}};
    opterr = 0;
    for (int c; (c = getopt_long(argc, argv, ":L:o:qhV", longs, nullptr)) != -1;) {
      switch (c) {
        case 'L': world.rope = cli::parse_positive("--rope", optarg); break;
        case restitution:
          world.restitution = cli::parse_probability("--restitution", optarg);
          restitution_given = true;
          break;
        case step:
          world.step = cli::parse_positive("--step", optarg);
          if (world.step > 0.01) throw_usage("--step must be at most 0.01 s");
          step_given = true;
          break;
        case physics_opt:
          physics = cli::parse_choice("--physics", optarg, {"kinematic", "mujoco"});
          break;
        case force:
          dynamic.force_limit = cli::parse_positive("--force-limit", optarg);
          dynamic_given = true;
          break;
        case bandwidth:
          dynamic.bandwidth = cli::parse_positive("--bandwidth", optarg);
          dynamic_given = true;
          break;
        case stroke:
          stroke_time = cli::parse_positive("--stroke", optarg);
          if (stroke_time > 10) throw_usage("--stroke must be at most 10 s");
          break;
        case trace:
          trace_path = cli::output_path(optarg, "--trace");
          if (trace_path == "-")
            throw_usage("--trace needs a file: the outcome rows go to standard output");
          break;
        case plan_opt: plan = cli::parse_choice("--plan", optarg, {"short", "long"}); break;
        case render_opt: render.path = cli::output_path(optarg, "--render"); break;
        case frames: render.parse("--frames", optarg); break;
        case frame_size: render.parse("--frame-size", optarg); break;
        case view: render.parse("--view", optarg); break;
        case 'o': output = cli::output_path(optarg); break;
        case binary: format = TableFormat::binary; break;
        case 'q': break;
        case 'h': std::fputs(help, stdout); return 0;
        case 'V': cli::print_version(); return 0;
        default: cli::bad_option(c, argv, longs);
      }
    }
    if (!trace_path.empty() && output != "-" && cli::same_file(trace_path, output))
      throw_usage("--trace and -o name the same file");  // (./x and x, two links to one file)
    const bool mujoco = physics == 1;
    if (mujoco && (step_given || restitution_given))
      throw_usage("--step and --restitution go with --physics kinematic");
    if (!mujoco && dynamic_given)
      throw_usage("--force-limit and --bandwidth go with --physics mujoco");
    if (stroke_time > 0 && plan >= 0) throw_usage("--plan and --stroke exclude each other");
    if ((plan >= 0 || stroke_time > 0) &&
        (optind < argc || !trace_path.empty() || !render.path.empty() || render.framing))
      throw_usage(std::string(plan >= 0 ? "--plan" : "--stroke") +
                  " reads no input; it does not go with a FILE, --trace or --render");
    if (stroke_time > 0 || (mujoco && plan >= 0)) {
      CupStroke swing;
      swing.stroke_time =
          stroke_time > 0 ? stroke_time : (plan == 0 ? cup_stroke_short : cup_stroke_long);
      Table table = trajectory_to_table(cup_stroke(swing));
      table.notes.push_back((plan >= 0
                                 ? std::string("the ") + (plan == 0 ? "short" : "long") +
                                       " demonstration swing of cup-sim(1) --physics mujoco"
                                 : std::string("a swing of the dynamic family of cup-sim(1)")) +
                            ": stroke time " + format_number(swing.stroke_time) + " s");
      Output out = Output::open(output);
      write_table(out, table, format);
      out.commit();
      return 0;
    }
    if (plan >= 0) {
      CupSwing swing;
      swing.back = plan == 0 ? cup_swing_short : cup_swing_long;
      Table table = trajectory_to_table(cup_swing(swing));
      table.notes.push_back(std::string("the ") + (plan == 0 ? "short" : "long") +
                            " demonstration swing of cup-sim(1): back " +
                            format_number(swing.back) + " m");
      Output out = Output::open(output);
      write_table(out, table, format);
      out.commit();
      return 0;
    }
    if (!render.path.empty() && !trace_path.empty() && cli::same_file(render.path, trace_path))
      throw_usage("--render and --trace name the same file");
    dynamic.cup.rope = world.rope;
    std::optional<MujocoCup> cup;
    if (mujoco) cup.emplace(dynamic);  // before any output: a bad model leaves no file
    Input in = Input::open(cli::single_input(argc, argv, optind));
    render.open(output);
    Output out = Output::open(output);
    std::vector<std::vector<CupSample>> rollouts;
    std::vector<std::vector<MujocoCupSample>> rollouts3;
    std::optional<Output> trace_out;
    if (!trace_path.empty()) trace_out.emplace(Output::open(trace_path));
    std::vector<std::string> columns = cup_outcome_columns();
    if (mujoco) columns.insert(columns.end(), {"tracking", "limited", "stretch", "speed"});
    RowWriter rows(out, {{"kind", "cup-outcome"}}, columns);
    long count = 0;
    std::vector<CupSample> path;
    std::vector<MujocoCupSample> path3;
    while (std::optional<Table> table = read_table(in)) {
      std::vector<double> row;
      Table tr;
      path.clear();
      if (render.out && count == cli::max_rendered_rollouts)
        throw_data(table->origin, "--render draws at most 16 roll-outs (one row each)");
      path3.clear();
      cli::at(table->origin, [&] {
        table->expect_kind("trajectory");
        const Eigen::Index ct = table->require_column("t"), cx = table->require_column("x"),
                           cz = table->require_column("z");
        const auto t = table->data.col(ct), x = table->data.col(cx), z = table->data.col(cz);
        if (!mujoco) {
          row = cup_outcome_row(
              simulate_cup(t, x, z, world, trace_out || render.out ? &path : nullptr));
          return;
        }
        const MujocoCupOutcome o =
            cup->simulate(t, x, z, trace_out || render.out ? &path3 : nullptr);
        row = cup_outcome_row(o.outcome);
        row.insert(row.end(), {o.tracking_error, o.force_limited, o.stretch, o.end_speed});
      });
      cli::at(table->origin, [&] { rows.write_row(row); });
      out.flush();
      if (trace_out) {
        tr.set_meta("kind", "cup-trace");
        if (!mujoco) {
          tr.columns = {"t", "cup.x", "cup.z", "ball.x", "ball.z"};
          tr.data.resize(static_cast<Eigen::Index>(path.size()), 5);
          for (std::size_t i = 0; i < path.size(); ++i)
            tr.data.row(static_cast<Eigen::Index>(i)) << path[i].t, path[i].cup.x(),
                path[i].cup.y(), path[i].ball.x(), path[i].ball.y();
        } else {
          tr.columns = {"t", "cup.x", "cup.z", "ball.x", "ball.y", "ball.z"};
          tr.data.resize(static_cast<Eigen::Index>(path3.size()), 6);
          for (std::size_t i = 0; i < path3.size(); ++i)
            tr.data.row(static_cast<Eigen::Index>(i)) << path3[i].t, path3[i].cup.x(),
                path3[i].cup.z(), path3[i].ball.x(), path3[i].ball.y(), path3[i].ball.z();
        }
        cli::at(table->origin, [&] { write_table(*trace_out, tr); });
      }
      if (render.out && mujoco) rollouts3.push_back(path3);
      if (render.out && !mujoco) rollouts.push_back(path);
      ++count;
    }
    if (count == 0) throw_data(in.name(), "no trajectory table in the input");
    if (render.out)
      render.commit(mujoco ? cup_picture(dynamic, rollouts3, render.picture)
                           : cup_picture(world, rollouts, render.picture));
    if (trace_out) trace_out->commit();
    rows.finish();
    out.commit();
    return 0;
  });
}
