<!-- grid.yaml's background demand as SUMO flows (a departure each second with probability veh/h ÷ 3600):
     the traffic python -m ars_workers.route.signal_prediction measures the actuated programs under. -->
<routes>
    <flow id="we" begin="0" end="100000" probability="0.0833" from="left1A1" to="E1right1" departLane="best"/>
    <flow id="sn1" begin="0" end="100000" probability="0.0417" from="bottom1B0" to="B2top1" departLane="best"/>
    <flow id="ns2" begin="0" end="100000" probability="0.0417" from="top2C2" to="C0bottom2" departLane="best"/>
    <flow id="sn3" begin="0" end="100000" probability="0.0417" from="bottom3D0" to="D2top3" departLane="best"/>
</routes>
