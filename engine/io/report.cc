#include "engine/io/report.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/io/atomic_file.h"

namespace sp::io {
namespace {

using json = nlohmann::ordered_json;

// Parses signals.csv (header row, then numbers) into columns; at most `max_rows` rows kept
// by uniform striding so that the report stays small.
bool parse_csv(const std::string& text, json* out, std::string* error, size_t max_rows = 4000) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) {
    *error = "signals.csv is empty";
    return false;
  }
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) names.push_back(c);
  }
  std::vector<std::vector<double>> cols(names.size());
  size_t row = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string c;
    size_t i = 0;
    while (std::getline(ss, c, ',') && i < cols.size()) {
      char* end = nullptr;
      double v = std::strtod(c.c_str(), &end);
      if (end == c.c_str()) {
        *error = "signals.csv: row " + std::to_string(row + 2) + " column " + std::to_string(i + 1) + " is not a number";
        return false;
      }
      cols[i++].push_back(v);
    }
    if (i != cols.size()) {
      *error = "signals.csv: row " + std::to_string(row + 2) + " has " + std::to_string(i) + " fields, expected " +
               std::to_string(cols.size());
      return false;
    }
    ++row;
  }
  const size_t stride = row > max_rows ? (row + max_rows - 1) / max_rows : 1;
  json j = json::object();
  for (size_t c = 0; c < names.size(); ++c) {
    json arr = json::array();
    for (size_t r = 0; r < cols[c].size(); r += stride) {
      double v = cols[c][r];
      arr.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    }
    j[names[c]] = std::move(arr);
  }
  *out = std::move(j);
  return true;
}

const char* kPage = R"HTML(<!doctype html>
<html><head><meta charset="utf-8"><title>stylephase run report</title>
<style>
body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#222;max-width:1100px}
h1{font-size:20px}h2{font-size:16px;margin-top:28px}
table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}
.ok{color:#070}.bad{color:#b00}canvas{border:1px solid #ddd;margin:6px 0}
.legend span{display:inline-block;margin-right:12px}
</style></head><body>
<h1>stylephase run report</h1>
<div id="summary"></div>
<h2>Metrics</h2><div id="metrics"></div>
<h2 id="replay-title" style="display:none">3D replay</h2>
<div id="replay"></div>
<h2>Signals</h2><div id="plots"></div>
<h2>Manifest</h2><pre id="manifest"></pre>
<script>
const DATA = __DATA__;
const COLORS=['#1f77b4','#d62728','#2ca02c','#ff7f0e','#9467bd','#8c564b','#e377c2','#7f7f7f','#bcbd22','#17becf'];
const m=DATA.manifest, sig=DATA.signals, t=sig['t']||[];
document.getElementById('summary').innerHTML=
 `<p>Outcome: <b class="${m.outcome==='completed'?'ok':'bad'}">${m.outcome_text||m.outcome}</b>`+
 (m.complete?'':' &mdash; the data covers only part of the experiment')+`</p>`+
 `<p>Experiment <b>${(m.experiment||{}).name||''}</b>: duration ${(m.experiment||{}).duration} s, step ${(m.experiment||{}).step} s, seed ${(m.experiment||{}).seed}; scene ${(m.scene_files||[]).map(f=>f.path).join(', ')}</p>`;
const mt=Object.entries(DATA.metrics||{});
document.getElementById('metrics').innerHTML=mt.length?'<table><tr><th>metric</th><th>value</th></tr>'+
 mt.map(([k,v])=>`<tr><td>${k}</td><td>${v===null?'undefined':v}</td></tr>`).join('')+'</table>':'<p>none</p>';
document.getElementById('manifest').textContent=JSON.stringify(m,null,2);
// Plots: one chart per signal (its elements [i] together), at most 10 series each, so that
// quantities of different scales (a phase and a style) do not share an axis.
const groups={};
for(const k of Object.keys(sig)){ if(k==='t')continue; const g=k.replace(/\[\d+\]$/,''); (groups[g]=groups[g]||[]).push(k); }
function plot(parent,title,names){
 const W=1000,H=220,L=60,R=10,T=20,B=30;
 const c=document.createElement('canvas'); c.width=W;c.height=H; const x=c.getContext('2d');
 let lo=Infinity,hi=-Infinity; for(const n of names)for(const v of sig[n])if(v!==null){lo=Math.min(lo,v);hi=Math.max(hi,v);}
 if(!isFinite(lo)){lo=0;hi=1;} if(hi-lo<1e-12){hi+=0.5;lo-=0.5;}
 const t0=t[0]||0,t1=t[t.length-1]||1, X=v=>L+(v-t0)/((t1-t0)||1)*(W-L-R), Y=v=>T+(hi-v)/(hi-lo)*(H-T-B);
 x.strokeStyle='#ccc';x.strokeRect(L,T,W-L-R,H-T-B);x.fillStyle='#444';x.font='11px sans-serif';
 x.fillText(hi.toPrecision(4),2,T+8);x.fillText(lo.toPrecision(4),2,H-B);x.fillText(t0.toFixed(2)+' s',L,H-10);x.fillText(t1.toFixed(2)+' s',W-R-50,H-10);
 x.font='bold 12px sans-serif';x.fillText(title,L+4,14);
 names.forEach((n,i)=>{x.strokeStyle=COLORS[i%10];x.beginPath();let s=false;const a=sig[n];
  for(let k=0;k<a.length;k++){if(a[k]===null){s=false;continue;}const px=X(t[k]),py=Y(a[k]);if(s)x.lineTo(px,py);else{x.moveTo(px,py);s=true;}}x.stroke();});
 parent.appendChild(c);
 const lg=document.createElement('div');lg.className='legend';
 lg.innerHTML=names.map((n,i)=>`<span style="color:${COLORS[i%10]}">&#9632; ${n}</span>`).join('');parent.appendChild(lg);
}
const P=document.getElementById('plots');
for(const [g,names] of Object.entries(groups)) for(let i=0;i<names.length;i+=10) plot(P,g+(names.length>10?` (${i/10+1})`:''),names.slice(i,i+10));
// 3D replay from recorded link positions "<body>.<link>.pos[0..2]" and the bodies' trees.
const bodies=(m.bodies||[]).map(b=>({name:b.name,links:b.links.filter(l=>sig[`${b.name}.${l.name}.pos[0]`])})).filter(b=>b.links.length);
if(bodies.length&&t.length){
 document.getElementById('replay-title').style.display='';
 const R=document.getElementById('replay');
 const c=document.createElement('canvas');c.width=700;c.height=420;R.appendChild(c);
 const s=document.createElement('input');s.type='range';s.min=0;s.max=t.length-1;s.value=0;s.style.width='700px';R.appendChild(document.createElement('br'));R.appendChild(s);
 const lab=document.createElement('span');R.appendChild(lab);
 const play=document.createElement('button');play.textContent='play';R.appendChild(play);
 const x=c.getContext('2d');let az=0.6,timer=null;
 c.onmousemove=e=>{if(e.buttons){az+=e.movementX*0.01;draw(+s.value);}};
 function P3(b,l,k){return [0,1,2].map(i=>sig[`${b}.${l}.pos[${i}]`][k]);}
 function draw(k){
  x.clearRect(0,0,c.width,c.height);
  let cx=0,cy=0,n=0;for(const b of bodies)for(const l of b.links){const p=P3(b.name,l.name,k);cx+=p[0];cy+=p[1];n++;}
  cx/=n;cy/=n;const S=180;
  const pr=p=>{const dx=p[0]-cx,dy=p[1]-cy;const u=Math.cos(az)*dx-Math.sin(az)*dy, d=Math.sin(az)*dx+Math.cos(az)*dy;return [350+S*u,380-S*p[2]+0.2*S*d];};
  x.strokeStyle='#999';x.beginPath();const g0=pr([cx-1,cy,0]),g1=pr([cx+1,cy,0]),g2=pr([cx,cy-1,0]),g3=pr([cx,cy+1,0]);x.moveTo(...g0);x.lineTo(...g1);x.moveTo(...g2);x.lineTo(...g3);x.stroke();
  bodies.forEach((b,bi)=>{x.strokeStyle=COLORS[bi%10];x.lineWidth=3;
   for(const l of b.links){ if(!l.parent)continue; if(!sig[`${b.name}.${l.parent}.pos[0]`])continue;
    const a=pr(P3(b.name,l.name,k)),q=pr(P3(b.name,l.parent,k));x.beginPath();x.moveTo(...a);x.lineTo(...q);x.stroke();}
   for(const l of b.links){const a=pr(P3(b.name,l.name,k));x.fillStyle=COLORS[bi%10];x.fillRect(a[0]-2,a[1]-2,4,4);}});
  lab.textContent=` t = ${t[k].toFixed(3)} s `;
 }
 s.oninput=()=>draw(+s.value);
 play.onclick=()=>{if(timer){clearInterval(timer);timer=null;play.textContent='play';return;}play.textContent='pause';
  timer=setInterval(()=>{let k=(+s.value+1)%t.length;s.value=k;draw(k);},20);};
 draw(0);
}
</script></body></html>
)HTML";

}  // namespace

bool make_html_report(const std::string& run_dir, std::string* html, std::string* error) {
  std::string csv, manifest_text, metrics_text;
  if (!read_file(run_dir + "/manifest.json", &manifest_text, error)) return false;
  if (!read_file(run_dir + "/signals.csv", &csv, error)) return false;
  if (!read_file(run_dir + "/metrics.json", &metrics_text, error)) metrics_text = "{}";
  json data;
  data["manifest"] = json::parse(manifest_text, nullptr, false);
  if (data["manifest"].is_discarded()) {
    *error = run_dir + "/manifest.json is not valid JSON";
    return false;
  }
  data["metrics"] = json::parse(metrics_text, nullptr, false);
  if (data["metrics"].is_discarded()) {
    *error = run_dir + "/metrics.json is not valid JSON";
    return false;
  }
  json sig;
  if (!parse_csv(csv, &sig, error)) {
    *error = run_dir + "/" + *error;
    return false;
  }
  data["signals"] = std::move(sig);
  std::string page = kPage;
  // "</" inside JSON strings would end the script element.
  std::string payload = data.dump();
  for (size_t p = 0; (p = payload.find("</", p)) != std::string::npos; p += 3) payload.replace(p, 2, "<\\/");
  page.replace(page.find("__DATA__"), 8, payload);
  *html = std::move(page);
  return true;
}

}  // namespace sp::io
