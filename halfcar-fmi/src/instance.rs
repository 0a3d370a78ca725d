//! One FMU instance in safe Rust: its model, state, inputs and where it is in the FMI 2.0
//! state machine. [`crate::glue`] turns the C calls into calls on this.

use halfcar_core::integrate::equilibrium;
use halfcar_core::{Model, Sample, dofs, states};

use crate::FmiError;
use crate::resources::Setup;
use crate::variables::{Layout, Var};

/// Which interface the instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// The importer integrates.
    ModelExchange,
    /// The FMU steps itself ([`Instance::do_step`]).
    CoSimulation,
}

/// Where an instance is in the FMI 2.0 state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After `fmi2Instantiate` (or `fmi2Reset`).
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// Model Exchange: event mode.
    Event,
    /// Model Exchange: continuous-time mode.
    Continuous,
    /// Co-Simulation: between steps.
    Stepping,
    /// After `fmi2Terminate`.
    Terminated,
}

impl Phase {
    fn describe(self) -> &'static str {
        match self {
            Phase::Instantiated => "before fmi2EnterInitializationMode",
            Phase::Initialization => "in initialization mode",
            Phase::Event => "in event mode",
            Phase::Continuous => "in continuous-time mode",
            Phase::Stepping => "after initialization (Co-Simulation)",
            Phase::Terminated => "after fmi2Terminate",
        }
    }
}

/// What [`Instance::get_fmu_state`] saves: everything a rollback needs.
#[derive(Clone, Debug)]
pub struct Snapshot<M: Model> {
    model: M,
    x: M::State,
    zr: M::Wheels<f64>,
    time: f64,
    phase: Phase,
}

/// One instance of an FMU of model type `M`.
///
/// ```
/// use halfcar_fmi::instance::{Instance, Interface};
/// use halfcar_fmi::resources::load_fixed;
/// let setup = load_fixed(halfcar_core::Paper4x4::paper(), None).unwrap();
/// let mut fmu = Instance::new(setup, Interface::CoSimulation);
/// let zr1 = 0; // value reference of input zr1
/// fmu.set_real(zr1, 0.05).unwrap();
/// fmu.enter_initialization().unwrap();
/// fmu.exit_initialization().unwrap();
/// assert!((fmu.get_real(2).unwrap() - 0.025).abs() < 0.01); // bounce: the hull leans on the front
/// fmu.do_step(0.0, 0.01).unwrap();
/// assert_eq!(fmu.time(), 0.01);
/// ```
#[derive(Debug)]
pub struct Instance<M: Model> {
    loaded: M,
    model: M,
    dt: f64,
    layout: Layout,
    interface: Interface,
    phase: Phase,
    time: f64,
    x: M::State,
    zr: M::Wheels<f64>,
    scratch: [M::State; 5],
}

impl<M: Model> Instance<M> {
    /// A new instance of `setup`'s model, at rest on a level road at height 0.
    pub fn new(setup: Setup<M>, interface: Interface) -> Self {
        let model = setup.model;
        let z = model.zero_state();
        Instance {
            layout: Layout::new(model.axles()),
            x: z.clone(),
            zr: model.zero_wheels(),
            scratch: [z.clone(), z.clone(), z.clone(), z.clone(), z],
            loaded: model.clone(),
            model,
            dt: setup.dt,
            interface,
            phase: Phase::Instantiated,
            time: 0.0,
        }
    }

    /// The model as it is now (parameters as set).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Where the instance is.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The variable table.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    fn phase_error(&self, function: &'static str) -> FmiError {
        FmiError::Phase {
            function,
            phase: self.phase.describe(),
        }
    }

    fn require(&self, function: &'static str, allowed: &[Phase]) -> Result<(), FmiError> {
        if allowed.contains(&self.phase) {
            Ok(())
        } else {
            Err(self.phase_error(function))
        }
    }

    /// Before the end of initialisation the state is the one it will start from: at rest in
    /// static equilibrium on the inputs' road heights, with the parameters as set (the solver
    /// is core's, the one every `halfcar simulate` run starts from).
    fn settle(&mut self) {
        if matches!(self.phase, Phase::Instantiated | Phase::Initialization) {
            let n = self.model.axles();
            let q = equilibrium(
                self.model.positions(),
                &self.model.params(),
                self.zr.as_ref(),
            );
            let x = self.x.as_mut();
            x[..dofs(n)].copy_from_slice(&q);
            x[dofs(n)..].fill(0.0);
        }
    }

    /// `fmi2SetupExperiment`: the start time, s.
    pub fn setup_experiment(&mut self, start: f64) -> Result<(), FmiError> {
        self.require("fmi2SetupExperiment", &[Phase::Instantiated])?;
        if !start.is_finite() {
            return Err(FmiError::Argument {
                function: "fmi2SetupExperiment",
                message: format!("startTime = {start}: allowed is a finite time"),
            });
        }
        self.time = start;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> Result<(), FmiError> {
        self.require("fmi2EnterInitializationMode", &[Phase::Instantiated])?;
        self.phase = Phase::Initialization;
        self.settle();
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: the state is fixed at rest on the road heights now set.
    pub fn exit_initialization(&mut self) -> Result<(), FmiError> {
        self.require("fmi2ExitInitializationMode", &[Phase::Initialization])?;
        self.settle();
        self.phase = match self.interface {
            Interface::ModelExchange => Phase::Event,
            Interface::CoSimulation => Phase::Stepping,
        };
        Ok(())
    }

    /// `fmi2EnterEventMode` (Model Exchange).
    pub fn enter_event_mode(&mut self) -> Result<(), FmiError> {
        self.require("fmi2EnterEventMode", &[Phase::Event, Phase::Continuous])?;
        self.phase = Phase::Event;
        Ok(())
    }

    /// `fmi2EnterContinuousTimeMode` (Model Exchange).
    pub fn enter_continuous_mode(&mut self) -> Result<(), FmiError> {
        self.require("fmi2EnterContinuousTimeMode", &[Phase::Event])?;
        self.phase = Phase::Continuous;
        Ok(())
    }

    /// Checks that an event-mode call is allowed now (`fmi2NewDiscreteStates`).
    pub fn check_event_mode(&self, function: &'static str) -> Result<(), FmiError> {
        self.require(function, &[Phase::Event])
    }

    /// Checks that a continuous-time call is allowed now.
    pub fn check_continuous(&self, function: &'static str) -> Result<(), FmiError> {
        if self.interface != Interface::ModelExchange {
            return Err(FmiError::Argument {
                function,
                message: "a Model Exchange function, and this instance is for Co-Simulation".into(),
            });
        }
        self.require(
            function,
            &[Phase::Initialization, Phase::Event, Phase::Continuous],
        )
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        if self.phase == Phase::Instantiated {
            return Err(self.phase_error("fmi2Terminate"));
        }
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to just after `fmi2Instantiate`, the FMU's own parameters included.
    pub fn reset(&mut self) {
        self.model = self.loaded.clone();
        self.zr = self.model.zero_wheels();
        self.x = self.model.zero_state();
        self.time = 0.0;
        self.phase = Phase::Instantiated;
    }

    /// `fmi2SetTime` (Model Exchange), s.
    pub fn set_time(&mut self, t: f64) -> Result<(), FmiError> {
        self.check_continuous("fmi2SetTime")?;
        self.time = t;
        Ok(())
    }

    /// The value of the variable with value reference `vr`.
    pub fn get_real(&self, vr: u32) -> Result<f64, FmiError> {
        let var = self.layout.var(vr).ok_or(FmiError::UnknownReference {
            function: "fmi2GetReal",
            vr,
            kind: "Real",
        })?;
        let x = self.x.as_ref();
        let needs_rate = matches!(var, Var::Derivative(_) | Var::BounceAccel | Var::PitchAccel);
        let rate = needs_rate.then(|| {
            let mut rate = self.model.zero_state();
            self.model.derivative(&self.x, &self.zr, &mut rate);
            rate
        });
        // The derived outputs are core's own definitions (those of `halfcar simulate`); the
        // rate is only read for the derivatives and accelerations.
        let sample = Sample {
            t: self.time,
            state: x,
            rate: rate.as_ref().map_or(x, |r| r.as_ref()),
            road: self.zr.as_ref(),
            envelope: self.zr.as_ref(),
            positions: self.model.positions(),
            tyre_stiffness: self.model.tyre_stiffness(),
            tyre_floor: self.model.tyre_floor(),
        };
        Ok(match var {
            Var::Road(i) => self.zr.as_ref()[i],
            Var::State(k) => x[k],
            Var::Derivative(k) => sample.rate[k],
            Var::Deflection(i) => sample.deflection(i),
            Var::TyreForce(i) => sample.tyre_force(i),
            Var::BounceAccel => sample.bounce_accel(),
            Var::PitchAccel => sample.pitch_accel(),
            Var::Param(p) => p.get(&self.model.params()),
        })
    }

    /// Sets the variable with value reference `vr`: an input at any time before
    /// `fmi2Terminate`, a parameter before the end of initialisation.
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), FmiError> {
        const F: &str = "fmi2SetReal";
        let var = self.layout.var(vr).ok_or(FmiError::UnknownReference {
            function: F,
            vr,
            kind: "Real",
        })?;
        let name = || self.layout.name(vr).to_string();
        match var {
            Var::Road(i) => {
                if self.phase == Phase::Terminated {
                    return Err(self.phase_error(F));
                }
                if !value.is_finite() {
                    return Err(FmiError::Argument {
                        function: F,
                        message: format!("{} = {value}: allowed is a finite height in m", name()),
                    });
                }
                self.zr.as_mut()[i] = value;
            }
            Var::Param(p) => {
                if !matches!(self.phase, Phase::Instantiated | Phase::Initialization) {
                    return Err(FmiError::NotSettable {
                        function: F,
                        name: name(),
                        why: "is a fixed parameter: settable only before fmi2ExitInitializationMode",
                    });
                }
                let mut params = self.model.params();
                p.set(&mut params, value);
                self.model
                    .set_params(&params)
                    .map_err(|source| FmiError::Param {
                        function: F,
                        source,
                    })?;
            }
            _ => {
                return Err(FmiError::NotSettable {
                    function: F,
                    name: name(),
                    why: "is calculated by the FMU: settable are the inputs zr1.. and the parameters",
                });
            }
        }
        self.settle();
        Ok(())
    }

    /// The continuous states (Model Exchange), in state-vector order.
    pub fn states(&self) -> &[f64] {
        self.x.as_ref()
    }

    /// `fmi2SetContinuousStates`.
    pub fn set_states(&mut self, x: &[f64]) -> Result<(), FmiError> {
        const F: &str = "fmi2SetContinuousStates";
        self.check_continuous(F)?;
        self.check_len(F, x.len())?;
        self.x.as_mut().copy_from_slice(x);
        Ok(())
    }

    /// Checks that `nx` is the number of states.
    pub fn check_len(&self, function: &'static str, nx: usize) -> Result<(), FmiError> {
        let s = states(self.model.axles());
        if nx != s {
            return Err(FmiError::Argument {
                function,
                message: format!("nx = {nx}: this FMU has {s} continuous states"),
            });
        }
        Ok(())
    }

    /// `fmi2GetDerivatives`: writes `ẋ` into `dx`.
    pub fn derivatives(&self, dx: &mut [f64]) -> Result<(), FmiError> {
        const F: &str = "fmi2GetDerivatives";
        self.check_continuous(F)?;
        self.check_len(F, dx.len())?;
        let mut rate = self.scratch[0].clone();
        self.model.derivative(&self.x, &self.zr, &mut rate);
        dx.copy_from_slice(rate.as_ref());
        Ok(())
    }

    /// `fmi2DoStep`: from `t` (which must be the instance's time) over `h` s, by classic RK4
    /// in equal substeps of at most the FMU's `dt`, the inputs held at their values at `t`
    /// (the importer's communication points are the only places the road can change, so no
    /// substep crosses a breakpoint).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        const F: &str = "fmi2DoStep";
        if self.interface != Interface::CoSimulation {
            return Err(FmiError::Argument {
                function: F,
                message: "a Co-Simulation function, and this instance is for Model Exchange".into(),
            });
        }
        self.require(F, &[Phase::Stepping])?;
        if (t - self.time).abs() > 1e-9 * self.dt.max(f64::EPSILON) * (1.0 + t.abs()) {
            return Err(FmiError::Argument {
                function: F,
                message: format!(
                    "currentCommunicationPoint = {t} s: allowed is the instance's time, {} s",
                    self.time
                ),
            });
        }
        halfcar_core::check::non_negative("communicationStepSize", h, "s").map_err(|e| {
            FmiError::Argument {
                function: F,
                message: e.to_string(),
            }
        })?;
        // Equal substeps, as few as keep each at most dt (a step of exactly dt is one).
        let count = ((h / self.dt) * (1.0 - 1e-12)).ceil().max(1.0);
        if count > 1e9 {
            return Err(FmiError::Argument {
                function: F,
                message: format!(
                    "communicationStepSize = {h}: over 1e9 substeps of {} s",
                    self.dt
                ),
            });
        }
        let sub = h / count;
        for _ in 0..count as u64 {
            self.rk4(sub);
        }
        self.time = t + h;
        if !self.x.as_ref().iter().all(|v| v.is_finite()) {
            return Err(FmiError::NonFinite {
                function: F,
                t: self.time,
            });
        }
        Ok(())
    }

    /// One classic RK4 step of `h` s with the road held: core's stage arithmetic, so the FMU
    /// steps as `simulate` does to the bit.
    fn rk4(&mut self, h: f64) {
        use halfcar_core::integrate::{rk4_axpy as axpy, rk4_combine};
        let [k1, k2, k3, k4, tmp] = &mut self.scratch;
        let (m, x, zr) = (&self.model, &mut self.x, &self.zr);
        m.derivative(x, zr, k1);
        axpy(tmp.as_mut(), x.as_ref(), 0.5 * h, k1.as_ref());
        m.derivative(tmp, zr, k2);
        axpy(tmp.as_mut(), x.as_ref(), 0.5 * h, k2.as_ref());
        m.derivative(tmp, zr, k3);
        axpy(tmp.as_mut(), x.as_ref(), h, k3.as_ref());
        m.derivative(tmp, zr, k4);
        rk4_combine(
            x.as_mut(),
            h,
            [k1.as_ref(), k2.as_ref(), k3.as_ref(), k4.as_ref()],
        );
    }

    /// `fmi2GetFMUstate`.
    pub fn get_fmu_state(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            x: self.x.clone(),
            zr: self.zr.clone(),
            time: self.time,
            phase: self.phase,
        }
    }

    /// `fmi2SetFMUstate`.
    pub fn set_fmu_state(&mut self, s: &Snapshot<M>) {
        self.model = s.model.clone();
        self.x = s.x.clone();
        self.zr = s.zr.clone();
        self.time = s.time;
        self.phase = s.phase;
    }
}
