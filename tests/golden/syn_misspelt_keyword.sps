bdy robot {
}
