<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:19.436979+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="416.4"/>
    </spider_network>

    <output>
        <output-file value="05.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="8.33"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="26"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="actuated"/>
        <tls.layout value="opposites"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="416.40,416.40" convBoundary="0.00,0.00,832.80,832.80" origBoundary="-416.40,-416.40,416.40,416.40" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="414.80,423.60 414.45,421.15 413.40,419.40 411.65,418.35 409.20,418.00"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.33" length="14.40" shape="414.80,423.60 414.80,409.20"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="8.00" length="4.07" shape="414.80,423.60 415.35,419.75 415.44,419.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="8.00" length="10.13" shape="415.44,419.60 417.00,417.00 419.75,415.35 423.60,414.80"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="423.60,418.00 421.15,418.35 419.40,419.40 418.35,421.15 418.00,423.60"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="8.33" length="14.40" shape="423.60,418.00 409.20,418.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.00" length="4.07" shape="423.60,418.00 419.75,417.45 419.60,417.36"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="8.00" length="10.13" shape="419.60,417.36 417.00,415.80 415.35,413.05 414.80,409.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="418.00,409.20 418.35,411.65 419.40,413.40 421.15,414.45 423.60,414.80"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="8.33" length="14.40" shape="418.00,409.20 418.00,423.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="8.00" length="4.07" shape="418.00,409.20 417.45,413.05 417.36,413.20"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="8.00" length="10.13" shape="417.36,413.20 415.80,415.80 413.05,417.45 409.20,418.00"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="6.51" length="9.03" shape="409.20,414.80 411.65,414.45 413.40,413.40 414.45,411.65 414.80,409.20"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="8.33" length="14.40" shape="409.20,414.80 423.60,414.80"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.00" length="4.07" shape="409.20,414.80 413.05,415.35 413.20,415.44"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="8.00" length="10.13" shape="413.20,415.44 415.80,417.00 417.45,419.75 418.00,423.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="8.33" length="21.49" shape="825.64,406.98 829.17,411.69 830.35,416.40 829.17,421.11 825.64,425.82"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="7.42" length="9.49" shape="825.64,406.98 829.49,411.80 829.99,415.08"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="7.42" length="9.82" shape="829.99,415.08 830.01,415.24 827.21,417.31 821.07,418.00"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.47" length="9.74" shape="821.07,414.80 824.17,414.45 825.58,413.41 825.32,411.67 823.38,409.24"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="7.42" length="19.31" shape="821.07,414.80 827.21,415.49 830.01,417.56 829.49,421.00 825.64,425.82"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.47" length="9.74" shape="823.38,423.56 825.32,421.13 825.58,419.39 824.17,418.35 821.07,418.00"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.33" length="16.33" shape="823.38,423.56 826.06,419.98 826.96,416.40 826.06,412.82 823.38,409.24"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="8.33" length="21.49" shape="425.82,825.64 421.11,829.17 416.40,830.35 411.69,829.17 406.98,825.64"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="7.42" length="9.49" shape="425.82,825.64 421.00,829.49 417.72,829.99"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="7.42" length="9.82" shape="417.72,829.99 417.56,830.01 415.49,827.21 414.80,821.07"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.47" length="9.74" shape="418.00,821.07 418.35,824.17 419.39,825.58 421.13,825.32 423.56,823.38"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="7.42" length="19.31" shape="418.00,821.07 417.31,827.21 415.24,830.01 411.80,829.49 406.98,825.64"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.47" length="9.74" shape="409.24,823.38 411.67,825.32 413.41,825.58 414.45,824.17 414.80,821.07"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.33" length="16.33" shape="409.24,823.38 412.82,826.06 416.40,826.96 419.98,826.06 423.56,823.38"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="8.33" length="21.49" shape="7.16,425.82 3.63,421.11 2.45,416.40 3.63,411.69 7.16,406.98"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="7.42" length="9.49" shape="7.16,425.82 3.31,421.00 2.81,417.72"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="7.42" length="9.82" shape="2.81,417.72 2.79,417.56 5.59,415.49 11.73,414.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="5.47" length="9.74" shape="11.73,418.00 8.63,418.35 7.22,419.39 7.48,421.13 9.42,423.56"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="7.42" length="19.31" shape="11.73,418.00 5.59,417.31 2.79,415.24 3.31,411.80 7.16,406.98"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.47" length="9.74" shape="9.42,409.24 7.48,411.67 7.22,413.41 8.63,414.45 11.73,414.80"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.33" length="16.33" shape="9.42,409.24 6.74,412.82 5.84,416.40 6.74,419.98 9.42,423.56"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.47" length="9.74" shape="414.80,11.73 414.45,8.63 413.41,7.22 411.67,7.48 409.24,9.42"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="7.42" length="19.31" shape="414.80,11.73 415.49,5.59 417.56,2.79 421.00,3.31 425.82,7.16"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.47" length="9.74" shape="423.56,9.42 421.13,7.48 419.39,7.22 418.35,8.63 418.00,11.73"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.33" length="16.33" shape="423.56,9.42 419.98,6.74 416.40,5.84 412.82,6.74 409.24,9.42"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="8.33" length="21.49" shape="406.98,7.16 411.69,3.63 416.40,2.45 421.11,3.63 425.82,7.16"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="7.42" length="9.49" shape="406.98,7.16 411.80,3.31 415.08,2.81"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="7.42" length="9.82" shape="415.08,2.81 415.24,2.79 417.31,5.59 418.00,11.73"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="8.33" length="397.47" shape="423.60,414.80 821.07,414.80"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="8.33" length="397.47" shape="418.00,423.60 418.00,821.07"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="8.33" length="397.47" shape="409.20,418.00 11.73,418.00"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="8.33" length="397.47" shape="414.80,409.20 414.80,11.73"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="8.33" length="397.47" shape="821.07,418.00 423.60,418.00"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="8.33" length="565.43" shape="825.64,425.82 425.82,825.64"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="8.33" length="565.43" shape="823.38,409.24 423.56,9.42"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="8.33" length="397.47" shape="414.80,821.07 414.80,423.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="8.33" length="565.43" shape="423.56,823.38 823.38,423.56"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="8.33" length="565.43" shape="406.98,825.64 7.16,425.82"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="8.33" length="397.47" shape="11.73,414.80 409.20,414.80"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="8.33" length="565.43" shape="9.42,423.56 409.24,823.38"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="8.33" length="565.43" shape="7.16,406.98 406.98,7.16"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="8.33" length="397.47" shape="418.00,11.73 418.00,409.20"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="8.33" length="565.43" shape="425.82,7.16 825.64,406.98"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="8.33" length="565.43" shape="409.24,9.42 9.42,409.24"/>
    </edge>

    <tlLogic id="A1" type="actuated" programID="0" offset="0">
        <phase duration="26" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="26" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="416.40" y="416.40" incLanes="B2A1_0 B1A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_12_0 :A1_3_0 :A1_4_0 :A1_13_0 :A1_6_0 :A1_7_0 :A1_14_0 :A1_9_0 :A1_10_0 :A1_15_0" shape="413.20,423.60 419.60,423.60 420.04,421.38 420.60,420.60 421.38,420.04 422.38,419.71 423.60,419.60 423.60,413.20 421.38,412.76 420.60,412.20 420.04,411.42 419.71,410.42 419.60,409.20 413.20,409.20 412.76,411.42 412.20,412.20 411.42,412.76 410.42,413.09 409.20,413.20 409.20,419.60 411.42,420.04 412.20,420.60 412.76,421.38 413.09,422.38">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="832.80" y="416.40" incLanes="B4B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="826.77,405.85 822.25,410.37 823.37,411.94 823.37,412.49 822.98,412.89 822.22,413.12 821.07,413.20 821.07,419.60 822.98,419.91 823.37,420.31 823.37,420.86 823.00,421.56 822.25,422.43 826.77,426.95 829.70,423.44 831.46,419.92 832.05,416.40 831.46,412.88 829.70,409.36">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="416.40" y="832.80" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="426.95,826.77 422.43,822.25 420.86,823.37 420.31,823.37 419.91,822.98 419.68,822.22 419.60,821.07 413.20,821.07 412.89,822.98 412.49,823.37 411.94,823.37 411.24,823.00 410.37,822.25 405.85,826.77 409.36,829.70 412.88,831.46 416.40,832.05 419.92,831.46 423.44,829.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="416.40" incLanes="B2B3_0 A1B3_0 B4B3_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0" shape="6.03,426.95 10.55,422.43 9.43,420.86 9.43,420.31 9.82,419.91 10.58,419.68 11.73,419.60 11.73,413.20 9.82,412.89 9.43,412.49 9.43,411.94 9.80,411.24 10.55,410.37 6.03,405.85 3.10,409.36 1.34,412.88 0.75,416.40 1.34,419.92 3.10,423.44">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="416.40" y="0.00" incLanes="A1B4_0 B1B4_0 B3B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_6_0" shape="413.20,11.73 419.60,11.73 419.91,9.82 420.31,9.43 420.86,9.43 421.56,9.80 422.43,10.55 426.95,6.03 423.44,3.10 419.92,1.34 416.40,0.75 412.88,1.34 409.36,3.10 405.85,6.03 410.37,10.55 411.94,9.43 412.49,9.43 412.89,9.82 413.12,10.58">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":A1_12_0" type="internal" x="415.44" y="419.60" incLanes=":A1_2_0 B4A1_0" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_13_0" type="internal" x="419.60" y="417.36" incLanes=":A1_5_0 B3A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0"/>
    <junction id=":A1_14_0" type="internal" x="417.36" y="413.20" incLanes=":A1_8_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_4_0 :A1_5_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_15_0" type="internal" x="413.20" y="415.44" incLanes=":A1_11_0 B1A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0"/>
    <junction id=":B1_6_0" type="internal" x="829.99" y="415.08" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="417.72" y="829.99" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
    <junction id=":B3_6_0" type="internal" x="2.81" y="417.72" incLanes=":B3_1_0 B4B3_0" intLanes=":B3_3_0 :B3_4_0 :B3_5_0"/>
    <junction id=":B4_6_0" type="internal" x="415.08" y="2.81" incLanes=":B4_5_0 B1B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_3_0"/>

    <connection from="A1B1" to="B1B4" fromLane="0" toLane="0" via=":B1_2_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_2_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4B1" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="L" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="B1B4" to="B4A1" fromLane="0" toLane="0" via=":B4_2_0" dir="r" state="M"/>
    <connection from="B1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="R" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B4" fromLane="0" toLane="0" via=":B1_5_0" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="R" state="M"/>
    <connection from="B3B4" to="B4B1" fromLane="0" toLane="0" via=":B4_4_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_5_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="B4B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B4B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B4" fromLane="0" toLane="0" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B3" fromLane="0" toLane="0" via=":A1_14_0" dir="l" state="m"/>
    <connection from=":A1_14" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="0" toLane="0" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="l" state="m"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_4" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_1" to="B3A1" fromLane="0" toLane="0" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_4" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_0" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_4" to="B4B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_5" to="B4A1" fromLane="0" toLane="0" via=":B4_6_0" dir="l" state="m"/>
    <connection from=":B4_6" to="B4A1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
