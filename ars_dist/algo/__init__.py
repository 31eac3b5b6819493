"""Pure math of paper Algorithm 1: the ARS update, running observation statistics, the linear and MLP
policies. numpy only: no Ray, no SUMO, no files beyond a policy's own .npz."""
