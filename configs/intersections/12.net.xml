<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:21.342836+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="325.0"/>
    </spider_network>

    <output>
        <output-file value="12.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="11.11"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="31"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="static"/>
        <tls.layout value="opposites"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="325.00,325.00" convBoundary="0.00,0.00,650.00,650.00" origBoundary="-325.00,-325.00,325.00,325.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="320.20,335.40 319.85,332.95 318.80,331.20 317.05,330.15 314.60,329.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="11.11" length="20.80" shape="320.20,335.40 320.20,314.60"/>
        <lane id=":A1_1_1" index="1" speed="11.11" length="20.80" shape="323.40,335.40 323.40,314.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" shape="323.40,335.40 324.11,330.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" shape="324.11,330.44 324.15,330.15 326.40,326.40 330.15,324.15 335.40,323.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="335.40,329.80 332.95,330.15 331.20,331.20 330.15,332.95 329.80,335.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="11.11" length="20.80" shape="335.40,329.80 314.60,329.80"/>
        <lane id=":A1_5_1" index="1" speed="11.11" length="20.80" shape="335.40,326.60 314.60,326.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="5.01" shape="335.40,326.60 330.44,325.89"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" shape="330.44,325.89 330.15,325.85 326.40,323.60 324.15,319.85 323.40,314.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="329.80,314.60 330.15,317.05 331.20,318.80 332.95,319.85 335.40,320.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="11.11" length="20.80" shape="329.80,314.60 329.80,335.40"/>
        <lane id=":A1_9_1" index="1" speed="11.11" length="20.80" shape="326.60,314.60 326.60,335.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" shape="326.60,314.60 325.89,319.56"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.26" length="14.34" shape="325.89,319.56 325.85,319.85 323.60,323.60 319.85,325.85 314.60,326.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="314.60,320.20 317.05,319.85 318.80,318.80 319.85,317.05 320.20,314.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="11.11" length="20.80" shape="314.60,320.20 335.40,320.20"/>
        <lane id=":A1_13_1" index="1" speed="11.11" length="20.80" shape="314.60,323.40 335.40,323.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="5.01" shape="314.60,323.40 319.56,324.11"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.26" length="14.34" shape="319.56,324.11 319.85,324.15 323.60,326.40 325.85,330.15 326.60,335.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="11.11" length="39.11" shape="639.64,307.85 646.07,316.43 648.21,325.00 646.07,333.57 639.64,342.15"/>
        <lane id=":B1_0_1" index="1" speed="11.11" length="33.95" shape="637.38,310.11 642.96,317.56 644.82,325.00 642.96,332.44 637.38,339.89"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.14" length="6.17" shape="637.38,310.11 640.53,315.42"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.14" length="17.40" shape="640.53,315.42 640.66,315.65 640.31,320.99 636.78,325.01 630.55,326.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.47" length="9.74" shape="630.55,320.20 633.64,319.85 635.06,318.81 634.79,317.07 632.85,314.64"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.14" length="23.57" shape="630.55,323.40 636.78,324.99 640.31,329.01 640.66,334.35 637.38,339.89"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.47" length="9.74" shape="632.85,335.36 634.79,332.93 635.06,331.19 633.64,330.15 630.55,329.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="10.18" length="23.63" shape="632.85,335.36 636.74,330.18 638.03,325.00 636.74,319.82 632.85,314.64"/>
        <lane id=":B1_6_1" index="1" speed="11.11" length="28.79" shape="635.11,337.62 639.85,331.31 641.43,325.00 639.85,318.69 635.11,312.38"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="11.11" length="39.11" shape="342.15,639.64 333.57,646.07 325.00,648.21 316.43,646.07 307.85,639.64"/>
        <lane id=":B2_0_1" index="1" speed="11.11" length="33.95" shape="339.89,637.38 332.44,642.96 325.00,644.82 317.56,642.96 310.11,637.38"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.14" length="6.17" shape="339.89,637.38 334.58,640.53"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.14" length="17.40" shape="334.58,640.53 334.35,640.66 329.01,640.31 324.99,636.78 323.40,630.55"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.47" length="9.74" shape="329.80,630.55 330.15,633.64 331.19,635.06 332.93,634.79 335.36,632.85"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.14" length="23.57" shape="326.60,630.55 325.01,636.78 320.99,640.31 315.65,640.66 310.11,637.38"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.47" length="9.74" shape="314.64,632.85 317.07,634.79 318.81,635.06 319.85,633.64 320.20,630.55"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="10.18" length="23.63" shape="314.64,632.85 319.82,636.74 325.00,638.03 330.18,636.74 335.36,632.85"/>
        <lane id=":B2_6_1" index="1" speed="11.11" length="28.79" shape="312.38,635.11 318.69,639.85 325.00,641.43 331.31,639.85 337.62,635.11"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="11.11" length="39.11" shape="10.36,342.15 3.93,333.57 1.79,325.00 3.93,316.43 10.36,307.85"/>
        <lane id=":B3_0_1" index="1" speed="11.11" length="33.95" shape="12.62,339.89 7.04,332.44 5.18,325.00 7.04,317.56 12.62,310.11"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.14" length="6.17" shape="12.62,339.89 9.47,334.58"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.14" length="17.40" shape="9.47,334.58 9.34,334.35 9.69,329.01 13.22,324.99 19.45,323.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.47" length="9.74" shape="19.45,329.80 16.36,330.15 14.94,331.19 15.21,332.93 17.15,335.36"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.14" length="23.57" shape="19.45,326.60 13.22,325.01 9.69,320.99 9.34,315.65 12.62,310.11"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.47" length="9.74" shape="17.15,314.64 15.21,317.07 14.94,318.81 16.36,319.85 19.45,320.20"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="10.18" length="23.63" shape="17.15,314.64 13.26,319.82 11.97,325.00 13.26,330.18 17.15,335.36"/>
        <lane id=":B3_6_1" index="1" speed="11.11" length="28.79" shape="14.89,312.38 10.15,318.69 8.57,325.00 10.15,331.31 14.89,337.62"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.47" length="9.74" shape="320.20,19.45 319.85,16.36 318.81,14.94 317.07,15.21 314.64,17.15"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="8.14" length="23.57" shape="323.40,19.45 324.99,13.22 329.01,9.69 334.35,9.34 339.89,12.62"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.47" length="9.74" shape="335.36,17.15 332.93,15.21 331.19,14.94 330.15,16.36 329.80,19.45"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="10.18" length="23.63" shape="335.36,17.15 330.18,13.26 325.00,11.97 319.82,13.26 314.64,17.15"/>
        <lane id=":B4_3_1" index="1" speed="11.11" length="28.79" shape="337.62,14.89 331.31,10.15 325.00,8.57 318.69,10.15 312.38,14.89"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="11.11" length="39.11" shape="307.85,10.36 316.43,3.93 325.00,1.79 333.57,3.93 342.15,10.36"/>
        <lane id=":B4_5_1" index="1" speed="11.11" length="33.95" shape="310.11,12.62 317.56,7.04 325.00,5.18 332.44,7.04 339.89,12.62"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.14" length="6.17" shape="310.11,12.62 315.42,9.47"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.14" length="17.40" shape="315.42,9.47 315.65,9.34 320.99,9.69 325.01,13.22 326.60,19.45"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="11.11" length="295.15" shape="335.40,320.20 630.55,320.20"/>
        <lane id="A1B1_1" index="1" speed="11.11" length="295.15" shape="335.40,323.40 630.55,323.40"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="11.11" length="295.15" shape="329.80,335.40 329.80,630.55"/>
        <lane id="A1B2_1" index="1" speed="11.11" length="295.15" shape="326.60,335.40 326.60,630.55"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="11.11" length="295.15" shape="314.60,329.80 19.45,329.80"/>
        <lane id="A1B3_1" index="1" speed="11.11" length="295.15" shape="314.60,326.60 19.45,326.60"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="11.11" length="295.15" shape="320.20,314.60 320.20,19.45"/>
        <lane id="A1B4_1" index="1" speed="11.11" length="295.15" shape="323.40,314.60 323.40,19.45"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="11.11" length="295.15" shape="630.55,329.80 335.40,329.80"/>
        <lane id="B1A1_1" index="1" speed="11.11" length="295.15" shape="630.55,326.60 335.40,326.60"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="11.11" length="420.72" shape="639.64,342.15 342.15,639.64"/>
        <lane id="B1B2_1" index="1" speed="11.11" length="420.72" shape="637.38,339.89 339.89,637.38"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="11.11" length="420.72" shape="632.85,314.64 335.36,17.15"/>
        <lane id="B1B4_1" index="1" speed="11.11" length="420.72" shape="635.11,312.38 337.62,14.89"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="11.11" length="295.15" shape="320.20,630.55 320.20,335.40"/>
        <lane id="B2A1_1" index="1" speed="11.11" length="295.15" shape="323.40,630.55 323.40,335.40"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="11.11" length="420.72" shape="335.36,632.85 632.85,335.36"/>
        <lane id="B2B1_1" index="1" speed="11.11" length="420.72" shape="337.62,635.11 635.11,337.62"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="11.11" length="420.72" shape="307.85,639.64 10.36,342.15"/>
        <lane id="B2B3_1" index="1" speed="11.11" length="420.72" shape="310.11,637.38 12.62,339.89"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="11.11" length="295.15" shape="19.45,320.20 314.60,320.20"/>
        <lane id="B3A1_1" index="1" speed="11.11" length="295.15" shape="19.45,323.40 314.60,323.40"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="11.11" length="420.72" shape="17.15,335.36 314.64,632.85"/>
        <lane id="B3B2_1" index="1" speed="11.11" length="420.72" shape="14.89,337.62 312.38,635.11"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="11.11" length="420.72" shape="10.36,307.85 307.85,10.36"/>
        <lane id="B3B4_1" index="1" speed="11.11" length="420.72" shape="12.62,310.11 310.11,12.62"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="11.11" length="295.15" shape="329.80,19.45 329.80,314.60"/>
        <lane id="B4A1_1" index="1" speed="11.11" length="295.15" shape="326.60,19.45 326.60,314.60"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="11.11" length="420.72" shape="342.15,10.36 639.64,307.85"/>
        <lane id="B4B1_1" index="1" speed="11.11" length="420.72" shape="339.89,12.62 637.38,310.11"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="11.11" length="420.72" shape="314.64,17.15 17.15,314.64"/>
        <lane id="B4B3_1" index="1" speed="11.11" length="420.72" shape="312.38,14.89 14.89,312.38"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="325.00" y="325.00" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="318.60,335.40 331.40,335.40 331.84,333.18 332.40,332.40 333.18,331.84 334.18,331.51 335.40,331.40 335.40,318.60 333.18,318.16 332.40,317.60 331.84,316.82 331.51,315.82 331.40,314.60 318.60,314.60 318.16,316.82 317.60,317.60 316.82,318.16 315.82,318.49 314.60,318.60 314.60,331.40 316.82,331.84 317.60,332.40 318.16,333.18 318.49,334.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="650.00" y="325.00" incLanes="B4B1_0 B4B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="640.77,306.72 631.72,315.77 632.85,317.34 632.84,317.89 632.46,318.29 631.69,318.52 630.55,318.60 630.55,331.40 632.46,331.71 632.84,332.11 632.85,332.66 632.47,333.36 631.72,334.23 640.77,343.28 645.85,337.19 648.90,331.09 649.91,325.00 648.90,318.91 645.85,312.81">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="325.00" y="650.00" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="343.28,640.77 334.23,631.72 332.66,632.85 332.11,632.84 331.71,632.46 331.48,631.69 331.40,630.55 318.60,630.55 318.29,632.46 317.89,632.84 317.34,632.85 316.64,632.47 315.77,631.72 306.72,640.77 312.81,645.85 318.91,648.90 325.00,649.91 331.09,648.90 337.19,645.85">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="325.00" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="9.23,343.28 18.28,334.23 17.15,332.66 17.16,332.11 17.54,331.71 18.31,331.48 19.45,331.40 19.45,318.60 17.54,318.29 17.16,317.89 17.15,317.34 17.53,316.64 18.28,315.77 9.23,306.72 4.15,312.81 1.10,318.91 0.09,325.00 1.10,331.09 4.15,337.19">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="325.00" y="0.00" incLanes="A1B4_0 A1B4_1 B1B4_0 B1B4_1 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_3_1 :B4_5_0 :B4_5_1 :B4_8_0" shape="318.60,19.45 331.40,19.45 331.71,17.54 332.11,17.16 332.66,17.15 333.36,17.53 334.23,18.28 343.28,9.23 337.19,4.15 331.09,1.10 325.00,0.09 318.91,1.10 312.81,4.15 306.72,9.23 315.77,18.28 317.34,17.15 317.89,17.16 318.29,17.54 318.52,18.31">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>

    <junction id=":A1_16_0" type="internal" x="324.11" y="330.44" incLanes=":A1_3_0 B4A1_0 B4A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="330.44" y="325.89" incLanes=":A1_7_0 B3A1_0 B3A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="325.89" y="319.56" incLanes=":A1_11_0 B2A1_0 B2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="319.56" y="324.11" incLanes=":A1_15_0 B1A1_0 B1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":B1_8_0" type="internal" x="640.53" y="315.42" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="334.58" y="640.53" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="9.47" y="334.58" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="315.42" y="9.47" incLanes=":B4_7_0 B1B4_0 B1B4_1" intLanes=":B4_1_0 :B4_3_0 :B4_3_1"/>

    <connection from="A1B1" to="B1B4" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4B1" fromLane="1" toLane="1" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="L" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_1" dir="L" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B1B4" to="B4A1" fromLane="0" toLane="0" via=":B4_2_0" dir="r" state="M"/>
    <connection from="B1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="R" state="M"/>
    <connection from="B1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_3_1" dir="R" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B4" fromLane="0" toLane="0" via=":B1_6_0" dir="R" state="M"/>
    <connection from="B2B1" to="B1B4" fromLane="1" toLane="1" via=":B1_6_1" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_0_1" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="R" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_1" dir="R" state="M"/>
    <connection from="B3B4" to="B4B1" fromLane="0" toLane="0" via=":B4_5_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4B1" fromLane="1" toLane="1" via=":B4_5_1" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_7_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B4B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B4B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" dir="L" state="M"/>
    <connection from="B4B1" to="B1A1" fromLane="1" toLane="1" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" dir="R" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_1" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B4" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B3" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B1_2" to="B1A1" fromLane="0" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_6" to="B1B4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B2_2" to="B2A1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_8_0" dir="l" state="m"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_5" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_0" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_5" to="B4B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_5" to="B4B1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B4_7" to="B4A1" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
