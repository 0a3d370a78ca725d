//! `modelDescription.xml`: the FMU's variables, units, interfaces and dependency structure,
//! written from the same [`Layout`] the glue looks value references up in.

use std::fmt::Write as _;

use halfcar_core::states;

use crate::resources::Vehicle;
use crate::variables::{Layout, Param, Var};

/// The units the variables use, with their SI base-unit exponents (kg, m, s, rad).
const UNITS: [(&str, [i32; 4]); 11] = [
    ("m", [0, 1, 0, 0]),
    ("rad", [0, 0, 0, 1]),
    ("m/s", [0, 1, -1, 0]),
    ("rad/s", [0, 0, -1, 1]),
    ("m/s2", [0, 1, -2, 0]),
    ("rad/s2", [0, 0, -2, 1]),
    ("N", [1, 1, -2, 0]),
    ("kg", [1, 0, 0, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
];

/// `s` with the five XML special characters escaped, for attribute values; tab, newline and
/// carriage return as character references (a parser would turn them into spaces), and the
/// characters XML 1.0 cannot hold at all (the other controls, U+FFFE, U+FFFF) as U+FFFD, so
/// the document is well-formed whatever the name.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push_str(&format!("&#{};", u32::from(c))),
            c if c < ' ' || c == '\u{fffe}' || c == '\u{ffff}' => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

/// Unit and description of a state or of its derivative.
fn state_meaning(n: usize, k: usize) -> (&'static str, &'static str, String) {
    let wheel = |k: usize| k - 2;
    match k {
        0 => (
            "m",
            "m/s",
            "hull bounce at the centre of gravity, up +".into(),
        ),
        1 => ("rad", "rad/s", "hull pitch, nose up +".into()),
        k if k < n + 2 => (
            "m",
            "m/s",
            format!("wheel {} displacement, up +", wheel(k) + 1),
        ),
        k if k == n + 2 => ("m/s", "m/s2", "hull bounce velocity".into()),
        k if k == n + 3 => ("rad/s", "rad/s2", "hull pitch rate".into()),
        k => ("m/s", "m/s2", format!("wheel {} velocity", k - n - 3)),
    }
}

/// The `modelDescription.xml` of an FMU of `vehicle` whose library is
/// `binaries/linux64/<identifier>.so`.
///
/// ```
/// let car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let v = halfcar_fmi::resources::Vehicle::new("4x4", &car, 1e-3);
/// let xml = halfcar_fmi::model_description(&v, "halfcar");
/// assert!(xml.contains(r#"<ModelExchange modelIdentifier="halfcar""#));
/// assert!(xml.contains(r#"name="zr2" valueReference="1" causality="input""#));
/// ```
pub fn model_description(vehicle: &Vehicle, identifier: &str) -> String {
    let n = vehicle.axles.len();
    let params = vehicle.params();
    let layout = Layout::of(&params);
    let s = states(n);
    let idx = |v: Var| layout.vr(v) + 1;
    let mut x = String::new();
    let id = escape(identifier);
    let _ = write!(
        x,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="{name}"
  guid="{guid}"
  description="halfcar: longitudinal half-car with {n} axles at {axles} m from the centre of gravity (front +); SI units"
  generationTool="halfcar {version}"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="{id}" canGetAndSetFMUstate="true" canNotUseMemoryManagementFunctions="true" completedIntegratorStepNotNeeded="true"/>
  <CoSimulation modelIdentifier="{id}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
"#,
        name = escape(&vehicle.name),
        guid = escape(&vehicle.guid),
        axles = vehicle
            .axles
            .iter()
            .map(|l| l.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        version = env!("CARGO_PKG_VERSION"),
    );
    for (unit, [kg, m, sec, rad]) in UNITS {
        let mut base = String::new();
        for (name, e) in [("kg", kg), ("m", m), ("s", sec), ("rad", rad)] {
            if e != 0 {
                let _ = write!(base, r#" {name}="{e}""#);
            }
        }
        let _ = writeln!(
            x,
            r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
            escape(unit)
        );
    }
    let _ = write!(
        x,
        r#"  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Contact" description="how a tyre meets the road">
      <Enumeration>
        <Item name="unilateral" value="0" description="the tyre pushes but never pulls: a wheel whose tyre force change would fall below -P (P its static load) leaves the ground"/>
        <Item name="linear" value="1" description="the textbook linear tyre spring, which pulls the wheel down when it would leave the ground"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="every error: bad calls, bad values, bad resources"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="{dt}"/>
  <ModelVariables>
"#,
        dt = vehicle.dt
    );
    for (vr, var) in layout.iter() {
        let name = escape(layout.name(vr));
        let (attrs, unit, description, real) = match var {
            Var::Road(i) => (
                r#"causality="input" variability="continuous""#,
                "m",
                format!("road height under wheel {}", i + 1),
                r#" start="0""#.to_string(),
            ),
            Var::State(k) => {
                let (unit, _, d) = state_meaning(n, k);
                let causality = if k < n + 2 { "output" } else { "local" };
                (
                    if causality == "output" {
                        r#"causality="output" variability="continuous" initial="calculated""#
                    } else {
                        r#"causality="local" variability="continuous" initial="calculated""#
                    },
                    unit,
                    format!("{d} (a state; at rest on the initial road heights)"),
                    String::new(),
                )
            }
            Var::Derivative(k) => {
                let (_, unit, d) = state_meaning(n, k);
                (
                    r#"causality="local" variability="continuous" initial="calculated""#,
                    unit,
                    format!("time derivative of the {d}"),
                    format!(r#" derivative="{}""#, idx(Var::State(k))),
                )
            }
            Var::Deflection(i) => (
                r#"causality="output" variability="continuous" initial="calculated""#,
                "m",
                format!(
                    "suspension deflection Zb + l theta - Zw of axle {}, extension +",
                    i + 1
                ),
                String::new(),
            ),
            Var::TyreForce(i) => (
                r#"causality="output" variability="continuous" initial="calculated""#,
                "N",
                format!(
                    "tyre force change Kw (zr - Zw) on wheel {}, more load +; under unilateral contact floored at -P, P its static load (the wheel is in the air)",
                    i + 1
                ),
                String::new(),
            ),
            Var::BounceAccel => (
                r#"causality="output" variability="continuous" initial="calculated""#,
                "m/s2",
                "hull vertical acceleration at the centre of gravity".into(),
                String::new(),
            ),
            Var::PitchAccel => (
                r#"causality="output" variability="continuous" initial="calculated""#,
                "rad/s2",
                "hull pitch acceleration".into(),
                String::new(),
            ),
            Var::Param(p) => {
                let (unit, d) = match p {
                    Param::Mb => ("kg", "hull mass".to_string()),
                    Param::Iy => (
                        "kg.m2",
                        "hull pitch inertia about the centre of gravity".into(),
                    ),
                    Param::Kb(i) => ("N/m", format!("suspension stiffness of axle {}", i + 1)),
                    Param::Cb(i) => ("N.s/m", format!("suspension damping of axle {}", i + 1)),
                    Param::Kw(i) => ("N/m", format!("tyre stiffness of axle {}", i + 1)),
                    Param::Mw(i) => ("kg", format!("wheel mass of axle {}", i + 1)),
                    Param::CbRebound(i) => (
                        "N.s/m",
                        format!(
                            "suspension damping of axle {} in rebound (extension); cb{0} acts in compression",
                            i + 1
                        ),
                    ),
                    Param::BumpGap(i) => (
                        "m",
                        format!(
                            "compression from the static position before the bump stop of axle {} touches (>= 0)",
                            i + 1
                        ),
                    ),
                    Param::BumpK(i) => (
                        "N/m",
                        format!("bump-stop stiffness of axle {} (>= 0; 0: no stop)", i + 1),
                    ),
                    Param::ReboundGap(i) => (
                        "m",
                        format!(
                            "extension from the static position before the rebound stop of axle {} touches (>= 0)",
                            i + 1
                        ),
                    ),
                    Param::ReboundK(i) => (
                        "N/m",
                        format!(
                            "rebound-stop stiffness of axle {} (>= 0; 0: no stop)",
                            i + 1
                        ),
                    ),
                };
                (
                    r#"causality="parameter" variability="fixed" initial="exact""#,
                    unit,
                    format!("{d}; settable before fmi2ExitInitializationMode"),
                    format!(r#" start="{}""#, p.get(&params)),
                )
            }
            Var::Contact => {
                let _ = writeln!(
                    x,
                    r#"    <ScalarVariable name="{name}" valueReference="{vr}" causality="parameter" variability="fixed" initial="exact" description="{}"><Enumeration declaredType="Contact" start="0"/></ScalarVariable>"#,
                    escape(
                        "tyre contact law: 0 unilateral (the default), 1 linear; an Enumeration, set with fmi2SetInteger before fmi2ExitInitializationMode"
                    )
                );
                continue;
            }
        };
        let _ = writeln!(
            x,
            r#"    <ScalarVariable name="{name}" valueReference="{vr}" {attrs} description="{}"><Real unit="{}"{real}/></ScalarVariable>"#,
            escape(&description),
            escape(unit)
        );
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let deps = Dependencies {
        layout: &layout,
        positions: &vehicle.axles,
    };
    x.push_str("    <Outputs>\n");
    for (vr, var) in layout.iter() {
        if let Some(d) = deps.continuous(var).filter(|_| is_output(n, var)) {
            unknown(&mut x, vr + 1, &d);
        }
    }
    x.push_str("    </Outputs>\n    <Derivatives>\n");
    for k in 0..s {
        let d = deps
            .continuous(Var::Derivative(k))
            .expect("derivatives have dependencies");
        unknown(&mut x, idx(Var::Derivative(k)), &d);
    }
    x.push_str("    </Derivatives>\n    <InitialUnknowns>\n");
    for (vr, var) in layout.iter() {
        if let Some(d) = deps.initial(var) {
            unknown(&mut x, vr + 1, &d);
        }
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// Whether `var` has causality output.
fn is_output(n: usize, var: Var) -> bool {
    matches!(
        var,
        Var::Deflection(_) | Var::TyreForce(_) | Var::BounceAccel | Var::PitchAccel
    ) || matches!(var, Var::State(k) if k < n + 2)
}

/// One `<Unknown>` with its sorted, de-duplicated dependencies (1-based indices).
fn unknown(x: &mut String, index: u32, deps: &[u32]) {
    let mut d = deps.to_vec();
    d.sort_unstable();
    d.dedup();
    let list = d.iter().map(u32::to_string).collect::<Vec<_>>().join(" ");
    let _ = writeln!(
        x,
        r#"      <Unknown index="{index}" dependencies="{list}"/>"#
    );
}

/// Which variables each unknown depends on, read off the equations of motion (see
/// [`halfcar_core`]'s crate documentation): structural dependencies, so a term counts whenever
/// its coefficient can be non-zero for some parameter values; an axle at the centre of gravity
/// (`l = 0`) gives no pitch terms. The nonlinear elements (stops, rebound damping, unilateral
/// contact) act through the same deflections, rates and tyre compressions as the linear
/// spring, damper and tyre, so they add no state or input dependency.
struct Dependencies<'a> {
    layout: &'a Layout,
    positions: &'a [f64],
}

impl Dependencies<'_> {
    fn idx(&self, v: Var) -> u32 {
        self.layout.vr(v) + 1
    }

    /// The states that the suspension force of axle `i` depends on: hull bounce and pitch (if
    /// the axle has a moment arm), its wheel, and their rates.
    fn suspension(&self, i: usize) -> Vec<u32> {
        let n = self.positions.len();
        let mut d = vec![
            self.idx(Var::State(0)),
            self.idx(Var::State(2 + i)),
            self.idx(Var::State(n + 2)),
            self.idx(Var::State(n + 4 + i)),
        ];
        if self.positions[i] != 0.0 {
            d.extend([self.idx(Var::State(1)), self.idx(Var::State(n + 3))]);
        }
        d
    }

    /// Dependencies on states and inputs during the run (`<Outputs>`, `<Derivatives>`), or
    /// `None` for a variable that is neither.
    fn continuous(&self, var: Var) -> Option<Vec<u32>> {
        let n = self.positions.len();
        let hull = |pitch: bool| -> Vec<u32> {
            (0..n)
                .filter(|&i| !pitch || self.positions[i] != 0.0)
                .flat_map(|i| self.suspension(i))
                .collect()
        };
        Some(match var {
            // An output that is a state depends on that state alone.
            Var::State(k) => vec![self.idx(Var::State(k))],
            Var::Derivative(k) if k < n + 2 => vec![self.idx(Var::State(n + 2 + k))],
            Var::Derivative(k) if k == n + 2 => hull(false),
            Var::Derivative(k) if k == n + 3 => hull(true),
            Var::Derivative(k) => {
                let i = k - n - 4;
                let mut d = self.suspension(i);
                d.push(self.idx(Var::Road(i)));
                d
            }
            Var::BounceAccel => hull(false),
            Var::PitchAccel => hull(true),
            Var::Deflection(i) => {
                let mut d = vec![self.idx(Var::State(0)), self.idx(Var::State(2 + i))];
                if self.positions[i] != 0.0 {
                    d.push(self.idx(Var::State(1)));
                }
                d
            }
            Var::TyreForce(i) => vec![self.idx(Var::State(2 + i)), self.idx(Var::Road(i))],
            Var::Road(_) | Var::Param(_) | Var::Contact => return None,
        })
    }

    /// Dependencies on inputs and exact parameters at initialisation (`<InitialUnknowns>`),
    /// or `None` for a variable that is not an initial unknown. The displacements at rest solve
    /// `K q = B zr` (every road height, suspension and tyre stiffness); the velocities are 0.
    fn initial(&self, var: Var) -> Option<Vec<u32>> {
        let n = self.positions.len();
        let statics: Vec<u32> = (0..n)
            .flat_map(|i| {
                [
                    self.idx(Var::Road(i)),
                    self.idx(Var::Param(Param::Kb(i))),
                    self.idx(Var::Param(Param::Kw(i))),
                ]
            })
            .collect();
        let everything: Vec<u32> = self
            .layout
            .iter()
            .filter(|(_, v)| matches!(v, Var::Road(_) | Var::Param(_) | Var::Contact))
            .map(|(vr, _)| vr + 1)
            .collect();
        // A tyre force is floored at minus its static load under unilateral contact: the load
        // is the weight (hull and wheels) shared out by the stiffnesses.
        let mut tyre = statics.clone();
        tyre.push(self.idx(Var::Param(Param::Mb)));
        tyre.extend((0..n).map(|i| self.idx(Var::Param(Param::Mw(i)))));
        tyre.push(self.idx(Var::Contact));
        Some(match var {
            Var::State(k) if k < n + 2 => statics,
            Var::State(_) => Vec::new(),
            Var::Derivative(k) if k < n + 2 => Vec::new(),
            // The accelerations at rest are the residual of the statics: every known may enter.
            Var::Derivative(_) | Var::BounceAccel | Var::PitchAccel => everything,
            Var::Deflection(_) => statics,
            Var::TyreForce(_) => tyre,
            Var::Road(_) | Var::Param(_) | Var::Contact => return None,
        })
    }
}
