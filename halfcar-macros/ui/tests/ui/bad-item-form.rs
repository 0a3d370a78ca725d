use halfcar_core::halfcar;

halfcar! {
    pub struct Apc4x4(axles: [2.38, -2.38]);
}

fn main() {}
