use halfcar_core::halfcar;

fn main() {
    let _car = halfcar!(wheels: [2.38, -2.38]);
}
