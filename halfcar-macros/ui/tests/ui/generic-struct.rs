use halfcar_core::halfcar;

halfcar! {
    pub struct Apc<T> { axles: [2.38, -2.38] }
}

fn main() {}
