<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:23.096676+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="403.2"/>
    </spider_network>

    <output>
        <output-file value="18.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="8.33"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="32"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="static"/>
        <tls.layout value="incoming"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="403.20,403.20" convBoundary="0.00,0.00,806.40,806.40" origBoundary="-403.20,-403.20,403.20,403.20" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="398.40,413.60 398.05,411.15 397.00,409.40 395.25,408.35 392.80,408.00"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.33" length="20.80" shape="398.40,413.60 398.40,392.80"/>
        <lane id=":A1_1_1" index="1" speed="8.33" length="20.80" shape="401.60,413.60 401.60,392.80"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.33" length="19.35" shape="401.60,413.60 402.35,408.35 404.60,404.60 408.35,402.35 413.60,401.60"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="413.60,408.00 411.15,408.35 409.40,409.40 408.35,411.15 408.00,413.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.33" length="20.80" shape="413.60,408.00 392.80,408.00"/>
        <lane id=":A1_5_1" index="1" speed="8.33" length="20.80" shape="413.60,404.80 392.80,404.80"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="8.33" length="19.35" shape="413.60,404.80 408.35,404.05 404.60,401.80 402.35,398.05 401.60,392.80"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="408.00,392.80 408.35,395.25 409.40,397.00 411.15,398.05 413.60,398.40"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="8.33" length="20.80" shape="408.00,392.80 408.00,413.60"/>
        <lane id=":A1_9_1" index="1" speed="8.33" length="20.80" shape="404.80,392.80 404.80,413.60"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.33" length="19.35" shape="404.80,392.80 404.05,398.05 401.80,401.80 398.05,404.05 392.80,404.80"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="392.80,398.40 395.25,398.05 397.00,397.00 398.05,395.25 398.40,392.80"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="8.33" length="20.80" shape="392.80,398.40 413.60,398.40"/>
        <lane id=":A1_13_1" index="1" speed="8.33" length="20.80" shape="392.80,401.60 413.60,401.60"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="8.33" length="19.35" shape="392.80,401.60 398.05,402.35 401.80,404.60 404.05,408.35 404.80,413.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="8.33" length="39.11" shape="796.04,386.05 802.47,394.63 804.61,403.20 802.47,411.77 796.04,420.35"/>
        <lane id=":B1_0_1" index="1" speed="8.33" length="33.95" shape="793.78,388.31 799.36,395.76 801.22,403.20 799.36,410.64 793.78,418.09"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.14" length="6.17" shape="793.78,388.31 796.93,393.62"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.14" length="17.40" shape="796.93,393.62 797.06,393.85 796.71,399.19 793.18,403.21 786.95,404.80"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="5.47" length="9.74" shape="786.95,398.40 790.04,398.05 791.46,397.01 791.19,395.27 789.25,392.84"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.14" length="23.57" shape="786.95,401.60 793.18,403.19 796.71,407.21 797.06,412.55 793.78,418.09"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="5.47" length="9.74" shape="789.25,413.56 791.19,411.13 791.46,409.39 790.04,408.35 786.95,408.00"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.33" length="23.63" shape="789.25,413.56 793.14,408.38 794.43,403.20 793.14,398.02 789.25,392.84"/>
        <lane id=":B1_6_1" index="1" speed="8.33" length="28.79" shape="791.51,415.82 796.25,409.51 797.83,403.20 796.25,396.89 791.51,390.58"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="8.33" length="39.11" shape="420.35,796.04 411.77,802.47 403.20,804.61 394.63,802.47 386.05,796.04"/>
        <lane id=":B2_0_1" index="1" speed="8.33" length="33.95" shape="418.09,793.78 410.64,799.36 403.20,801.22 395.76,799.36 388.31,793.78"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.14" length="6.17" shape="418.09,793.78 412.78,796.93"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.14" length="17.40" shape="412.78,796.93 412.55,797.06 407.21,796.71 403.19,793.18 401.60,786.95"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="5.47" length="9.74" shape="408.00,786.95 408.35,790.04 409.39,791.46 411.13,791.19 413.56,789.25"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.14" length="23.57" shape="404.80,786.95 403.21,793.18 399.19,796.71 393.85,797.06 388.31,793.78"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="5.47" length="9.74" shape="392.84,789.25 395.27,791.19 397.01,791.46 398.05,790.04 398.40,786.95"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.33" length="23.63" shape="392.84,789.25 398.02,793.14 403.20,794.43 408.38,793.14 413.56,789.25"/>
        <lane id=":B2_6_1" index="1" speed="8.33" length="28.79" shape="390.58,791.51 396.89,796.25 403.20,797.83 409.51,796.25 415.82,791.51"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="8.33" length="39.11" shape="10.36,420.35 3.93,411.77 1.79,403.20 3.93,394.63 10.36,386.05"/>
        <lane id=":B3_0_1" index="1" speed="8.33" length="33.95" shape="12.62,418.09 7.04,410.64 5.18,403.20 7.04,395.76 12.62,388.31"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.14" length="6.17" shape="12.62,418.09 9.47,412.78"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.14" length="17.40" shape="9.47,412.78 9.34,412.55 9.69,407.21 13.22,403.19 19.45,401.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.47" length="9.74" shape="19.45,408.00 16.36,408.35 14.94,409.39 15.21,411.13 17.15,413.56"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.14" length="23.57" shape="19.45,404.80 13.22,403.21 9.69,399.19 9.34,393.85 12.62,388.31"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="5.47" length="9.74" shape="17.15,392.84 15.21,395.27 14.94,397.01 16.36,398.05 19.45,398.40"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="8.33" length="23.63" shape="17.15,392.84 13.26,398.02 11.97,403.20 13.26,408.38 17.15,413.56"/>
        <lane id=":B3_6_1" index="1" speed="8.33" length="28.79" shape="14.89,390.58 10.15,396.89 8.57,403.20 10.15,409.51 14.89,415.82"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.47" length="9.74" shape="398.40,19.45 398.05,16.36 397.01,14.94 395.27,15.21 392.84,17.15"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="8.14" length="23.57" shape="401.60,19.45 403.19,13.22 407.21,9.69 412.55,9.34 418.09,12.62"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.47" length="9.74" shape="413.56,17.15 411.13,15.21 409.39,14.94 408.35,16.36 408.00,19.45"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.33" length="23.63" shape="413.56,17.15 408.38,13.26 403.20,11.97 398.02,13.26 392.84,17.15"/>
        <lane id=":B4_3_1" index="1" speed="8.33" length="28.79" shape="415.82,14.89 409.51,10.15 403.20,8.57 396.89,10.15 390.58,14.89"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.33" length="39.11" shape="386.05,10.36 394.63,3.93 403.20,1.79 411.77,3.93 420.35,10.36"/>
        <lane id=":B4_5_1" index="1" speed="8.33" length="33.95" shape="388.31,12.62 395.76,7.04 403.20,5.18 410.64,7.04 418.09,12.62"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.14" length="6.17" shape="388.31,12.62 393.62,9.47"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.14" length="17.40" shape="393.62,9.47 393.85,9.34 399.19,9.69 403.21,13.22 404.80,19.45"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="8.33" length="373.35" shape="413.60,398.40 786.95,398.40"/>
        <lane id="A1B1_1" index="1" speed="8.33" length="373.35" shape="413.60,401.60 786.95,401.60"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="8.33" length="373.35" shape="408.00,413.60 408.00,786.95"/>
        <lane id="A1B2_1" index="1" speed="8.33" length="373.35" shape="404.80,413.60 404.80,786.95"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="8.33" length="373.35" shape="392.80,408.00 19.45,408.00"/>
        <lane id="A1B3_1" index="1" speed="8.33" length="373.35" shape="392.80,404.80 19.45,404.80"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="8.33" length="373.35" shape="398.40,392.80 398.40,19.45"/>
        <lane id="A1B4_1" index="1" speed="8.33" length="373.35" shape="401.60,392.80 401.60,19.45"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="8.33" length="373.35" shape="786.95,408.00 413.60,408.00"/>
        <lane id="B1A1_1" index="1" speed="8.33" length="373.35" shape="786.95,404.80 413.60,404.80"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="8.33" length="531.31" shape="796.04,420.35 420.35,796.04"/>
        <lane id="B1B2_1" index="1" speed="8.33" length="531.31" shape="793.78,418.09 418.09,793.78"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="8.33" length="531.31" shape="789.25,392.84 413.56,17.15"/>
        <lane id="B1B4_1" index="1" speed="8.33" length="531.31" shape="791.51,390.58 415.82,14.89"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="8.33" length="373.35" shape="398.40,786.95 398.40,413.60"/>
        <lane id="B2A1_1" index="1" speed="8.33" length="373.35" shape="401.60,786.95 401.60,413.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="8.33" length="531.31" shape="413.56,789.25 789.25,413.56"/>
        <lane id="B2B1_1" index="1" speed="8.33" length="531.31" shape="415.82,791.51 791.51,415.82"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="8.33" length="531.31" shape="386.05,796.04 10.36,420.35"/>
        <lane id="B2B3_1" index="1" speed="8.33" length="531.31" shape="388.31,793.78 12.62,418.09"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="8.33" length="373.35" shape="19.45,398.40 392.80,398.40"/>
        <lane id="B3A1_1" index="1" speed="8.33" length="373.35" shape="19.45,401.60 392.80,401.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="8.33" length="531.31" shape="17.15,413.56 392.84,789.25"/>
        <lane id="B3B2_1" index="1" speed="8.33" length="531.31" shape="14.89,415.82 390.58,791.51"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="8.33" length="531.31" shape="10.36,386.05 386.05,10.36"/>
        <lane id="B3B4_1" index="1" speed="8.33" length="531.31" shape="12.62,388.31 388.31,12.62"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="8.33" length="373.35" shape="408.00,19.45 408.00,392.80"/>
        <lane id="B4A1_1" index="1" speed="8.33" length="373.35" shape="404.80,19.45 404.80,392.80"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="8.33" length="531.31" shape="420.35,10.36 796.04,386.05"/>
        <lane id="B4B1_1" index="1" speed="8.33" length="531.31" shape="418.09,12.62 793.78,388.31"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="8.33" length="531.31" shape="392.84,17.15 17.15,392.84"/>
        <lane id="B4B3_1" index="1" speed="8.33" length="531.31" shape="390.58,14.89 14.89,390.58"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="32" state="GGGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="32" state="rrrrGGGGrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrr"/>
        <phase duration="32" state="rrrrrrrrGGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrr"/>
        <phase duration="32" state="rrrrrrrrrrrrGGGG"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="403.20" y="403.20" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_15_0" shape="396.80,413.60 409.60,413.60 410.04,411.38 410.60,410.60 411.38,410.04 412.38,409.71 413.60,409.60 413.60,396.80 411.38,396.36 410.60,395.80 410.04,395.02 409.71,394.02 409.60,392.80 396.80,392.80 396.36,395.02 395.80,395.80 395.02,396.36 394.02,396.69 392.80,396.80 392.80,409.60 395.02,410.04 395.80,410.60 396.36,411.38 396.69,412.38">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="806.40" y="403.20" incLanes="B4B1_0 B4B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_8_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1" shape="797.17,384.92 788.12,393.97 789.25,395.54 789.24,396.09 788.86,396.49 788.09,396.72 786.95,396.80 786.95,409.60 788.86,409.91 789.24,410.31 789.25,410.86 788.87,411.56 788.12,412.43 797.17,421.48 802.25,415.39 805.30,409.29 806.31,403.20 805.30,397.11 802.25,391.01">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="403.20" y="806.40" incLanes="B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="421.48,797.17 412.43,788.12 410.86,789.25 410.31,789.24 409.91,788.86 409.68,788.09 409.60,786.95 396.80,786.95 396.49,788.86 396.09,789.24 395.54,789.25 394.84,788.87 393.97,788.12 384.92,797.17 391.01,802.25 397.11,805.30 403.20,806.31 409.29,805.30 415.39,802.25">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="403.20" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="9.23,421.48 18.28,412.43 17.15,410.86 17.16,410.31 17.54,409.91 18.31,409.68 19.45,409.60 19.45,396.80 17.54,396.49 17.16,396.09 17.15,395.54 17.53,394.84 18.28,393.97 9.23,384.92 4.15,391.01 1.10,397.11 0.09,403.20 1.10,409.29 4.15,415.39">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="403.20" y="0.00" incLanes="A1B4_0 A1B4_1 B1B4_0 B1B4_1 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_3_1 :B4_5_0 :B4_5_1 :B4_8_0" shape="396.80,19.45 409.60,19.45 409.91,17.54 410.31,17.16 410.86,17.15 411.56,17.53 412.43,18.28 421.48,9.23 415.39,4.15 409.29,1.10 403.20,0.09 397.11,1.10 391.01,4.15 384.92,9.23 393.97,18.28 395.54,17.15 396.09,17.16 396.49,17.54 396.72,18.31">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>

    <junction id=":B1_8_0" type="internal" x="796.93" y="393.62" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_4_0 :B1_6_0 :B1_6_1"/>
    <junction id=":B2_8_0" type="internal" x="412.78" y="796.93" incLanes=":B2_2_0 B3B2_0 B3B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":B3_8_0" type="internal" x="9.47" y="412.78" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="393.62" y="9.47" incLanes=":B4_7_0 B1B4_0 B1B4_1" intLanes=":B4_1_0 :B4_3_0 :B4_3_1"/>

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
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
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
