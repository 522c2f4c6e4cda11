#include "tools/lab/live_view/live_page.hpp"

namespace mmc::live_view {
namespace {

constexpr std::string_view kHead = R"page(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>mmc live view</title>
<style>
 body { font: 14px sans-serif; margin: 12px; display: flex; gap: 16px; background: #fafafa; }
 svg { background: #fff; border: 1px solid #999; width: 640px; height: auto; }
 .red { fill: #d33; } .blue { fill: #36c; }
 .truth { fill: none; stroke: #000; stroke-width: 0.04; stroke-dasharray: 0.12 0.08; }
 .missed { opacity: 0.4; }
 table { border-collapse: collapse; } td { padding: 2px 8px; } h2 { font-size: 15px; margin: 10px 0 4px; }
 .bar { display: inline-block; height: 8px; background: #6a6; } .over { background: #c33; }
 #age { color: #666; }
</style></head>
<body>
<svg id="table" xmlns="http://www.w3.org/2000/svg"></svg>
<div>
 <h2>Field</h2><table id="field"></table>
 <h2>Plan</h2><table id="plan"></table>
 <h2>Coils</h2><table id="coils"></table>
 <p id="age"></p>
 <p>Filled: cubes as the vision tracks them. Dashed: the simulator's truth (simulated tables).</p>
</div>
<script>
const initial = )page";

constexpr std::string_view kTail = R"page(;
const svgNs = "http://www.w3.org/2000/svg";
function rows(id, pairs) {
  const t = document.getElementById(id);
  t.replaceChildren();
  for (const [k, v] of pairs) {
    const tr = t.insertRow();
    tr.insertCell().textContent = k;
    const cell = tr.insertCell();
    if (v instanceof Node) cell.appendChild(v); else cell.textContent = v;
  }
}
function fixed(v, d) { return v === null || v === undefined ? "–" : Number(v).toFixed(d); }
function square(c, r, h, cls) {
  // Millimetres, y up: the table's frame.
  const s = document.createElementNS(svgNs, "rect");
  s.setAttribute("x", -r); s.setAttribute("y", -r); s.setAttribute("width", 2 * r); s.setAttribute("height", 2 * r);
  s.setAttribute("transform", `translate(${c.x * 1000} ${h - c.y * 1000}) rotate(${-c.theta * 180 / Math.PI})`);
  s.setAttribute("class", cls);
  s.setAttribute("data-cube", c.id);
  return s;
}
function draw(v) {
  const w = v.workspace.width * 1000, h = v.workspace.height * 1000, r = v.workspace.cube_radius * 1000;
  const svg = document.getElementById("table");
  svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
  svg.replaceChildren();
  if (v.tracked) for (const c of v.tracked.cubes) svg.appendChild(square(c, r, h, `cube tracked ${c.type}` + (c.misses > 0 ? " missed" : "")));
  if (v.truth) for (const c of v.truth.cubes) svg.appendChild(square(c, r, h, "cube truth"));
  const f = v.field;
  rows("field", f ? [["azimuth", fixed(f.azimuth * 180 / Math.PI, 1) + "°"], ["elevation", f.elevation],
                     ["magnitude", fixed(f.magnitude * 1000, 2) + " mT"], ["lab time", fixed(f.lab_time, 1) + " s"]]
                  : [["", "no field command yet"]]);
  const p = v.plan;
  const now = v.mmcd ? [["now", v.mmcd.doing + (v.mmcd.status === "ok" ? "" : " (" + v.mmcd.status + ")")]] : [];
  rows("plan", p ? [...now, ["goal", p.goal_seq < 0 ? "mmcd --goal" : p.goal_seq], ["result", p.success ? "planned" : "failed: " + p.failure],
                    ["motions", p.motions], ["cost", fixed(p.cost, 2) + " rad"], ["planning", fixed(p.planning_time_s, 2) + " s"],
                    ["structures tracked", v.tracked ? v.tracked.structures : "–"],
                    ["structures (truth)", v.truth ? v.truth.structures : "–"]]
                 : [...now, ["", "no plan yet"]]);
  const k = v.coils;
  if (!k) { rows("coils", [["", "no coil status"]]); } else {
    const out = [["link", k.link_ok ? `up (${k.backend})` : "DOWN " + k.message], ["faults", k.faults]];
    ["x", "y", "z"].forEach((axis, i) => {
      const span = document.createElement("span");
      const limit = v.max_current ? v.max_current[i] : null;
      const a = k.current[i];
      span.textContent = `${fixed(a, 3)} A` + (limit ? ` of ${fixed(limit, 2)}` : "") + `, ${fixed(k.temperature[i], 1)} °C `;
      if (limit && a !== null) {
        const bar = document.createElement("span");
        bar.className = "bar" + (Math.abs(a) > limit ? " over" : "");
        bar.style.width = Math.min(100, 100 * Math.abs(a) / limit) + "px";
        span.appendChild(bar);
      }
      out.push([`coil ${axis}`, span]);
    });
    rows("coils", out);
  }
  document.getElementById("age").textContent = `view version ${v.version}, drawn ${new Date().toLocaleTimeString()}`;
}
draw(initial);
if (window.EventSource) new EventSource("events").onmessage = (e) => draw(JSON.parse(e.data));
</script>
</body></html>
)page";

}  // namespace

std::string live_page(std::string_view snapshot_json) {
  // Inside a script element "</" would end it; "<\/" means the same in JSON.
  std::string json;
  for (std::size_t i = 0; i < snapshot_json.size(); ++i) {
    if (snapshot_json[i] == '<' && i + 1 < snapshot_json.size() && snapshot_json[i + 1] == '/') {
      json += "<\\/";
      ++i;
    } else {
      json += snapshot_json[i];
    }
  }
  return std::string(kHead) + json + std::string(kTail);
}

}  // namespace mmc::live_view
