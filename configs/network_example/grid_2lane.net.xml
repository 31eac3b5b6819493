<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T06:38:36.676648+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.length value="250"/>
        <grid.x-number value="5"/>
        <grid.y-number value="3"/>
        <grid.attach-length value="150"/>
    </grid_network>

    <output>
        <output-file value="configs/network_example/grid_2lane.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.set value="B1,C1,D1"/>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1300.00,800.00" origBoundary="0.00,0.00,1300.00,800.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="145.20,160.40 144.85,157.95 143.80,156.20 142.05,155.15 139.60,154.80"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="20.80" shape="145.20,160.40 145.20,139.60"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="20.80" shape="148.40,160.40 148.40,139.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="9.26" length="5.01" shape="148.40,160.40 149.11,155.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="9.26" length="14.34" shape="149.11,155.44 149.15,155.15 151.40,151.40 155.15,149.15 160.40,148.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="6.51" length="9.03" shape="160.40,154.80 157.95,155.15 156.20,156.20 155.15,157.95 154.80,160.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="13.89" length="20.80" shape="160.40,154.80 139.60,154.80"/>
        <lane id=":A0_5_1" index="1" speed="13.89" length="20.80" shape="160.40,151.60 139.60,151.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="9.26" length="19.35" shape="160.40,151.60 155.15,150.85 151.40,148.60 149.15,144.85 148.40,139.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="6.51" length="9.03" shape="154.80,139.60 155.15,142.05 156.20,143.80 157.95,144.85 160.40,145.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="13.89" length="20.80" shape="154.80,139.60 154.80,160.40"/>
        <lane id=":A0_9_1" index="1" speed="13.89" length="20.80" shape="151.60,139.60 151.60,160.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="9.26" length="5.01" shape="151.60,139.60 150.89,144.56"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="9.26" length="14.34" shape="150.89,144.56 150.85,144.85 148.60,148.60 144.85,150.85 139.60,151.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="6.51" length="9.03" shape="139.60,145.20 142.05,144.85 143.80,143.80 144.85,142.05 145.20,139.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="20.80" shape="139.60,145.20 160.40,145.20"/>
        <lane id=":A0_13_1" index="1" speed="13.89" length="20.80" shape="139.60,148.40 160.40,148.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="9.26" length="19.35" shape="139.60,148.40 144.85,149.15 148.60,151.40 150.85,155.15 151.60,160.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="145.20,410.40 144.85,407.95 143.80,406.20 142.05,405.15 139.60,404.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="20.80" shape="145.20,410.40 145.20,389.60"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="20.80" shape="148.40,410.40 148.40,389.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" shape="148.40,410.40 149.11,405.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" shape="149.11,405.44 149.15,405.15 151.40,401.40 155.15,399.15 160.40,398.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="160.40,404.80 157.95,405.15 156.20,406.20 155.15,407.95 154.80,410.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="20.80" shape="160.40,404.80 139.60,404.80"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="20.80" shape="160.40,401.60 139.60,401.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="19.35" shape="160.40,401.60 155.15,400.85 151.40,398.60 149.15,394.85 148.40,389.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="154.80,389.60 155.15,392.05 156.20,393.80 157.95,394.85 160.40,395.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="20.80" shape="154.80,389.60 154.80,410.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="20.80" shape="151.60,389.60 151.60,410.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" shape="151.60,389.60 150.89,394.56"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" shape="150.89,394.56 150.85,394.85 148.60,398.60 144.85,400.85 139.60,401.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="139.60,395.20 142.05,394.85 143.80,393.80 144.85,392.05 145.20,389.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="20.80" shape="139.60,395.20 160.40,395.20"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="20.80" shape="139.60,398.40 160.40,398.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="19.35" shape="139.60,398.40 144.85,399.15 148.60,401.40 150.85,405.15 151.60,410.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="145.20,660.40 144.85,657.95 143.80,656.20 142.05,655.15 139.60,654.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" shape="145.20,660.40 145.20,639.60"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="20.80" shape="148.40,660.40 148.40,639.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.26" length="5.01" shape="148.40,660.40 149.11,655.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="9.26" length="14.34" shape="149.11,655.44 149.15,655.15 151.40,651.40 155.15,649.15 160.40,648.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="160.40,654.80 157.95,655.15 156.20,656.20 155.15,657.95 154.80,660.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="20.80" shape="160.40,654.80 139.60,654.80"/>
        <lane id=":A2_5_1" index="1" speed="13.89" length="20.80" shape="160.40,651.60 139.60,651.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="9.26" length="19.35" shape="160.40,651.60 155.15,650.85 151.40,648.60 149.15,644.85 148.40,639.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" shape="154.80,639.60 155.15,642.05 156.20,643.80 157.95,644.85 160.40,645.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="20.80" shape="154.80,639.60 154.80,660.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="20.80" shape="151.60,639.60 151.60,660.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="5.01" shape="151.60,639.60 150.89,644.56"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="9.26" length="14.34" shape="150.89,644.56 150.85,644.85 148.60,648.60 144.85,650.85 139.60,651.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="6.51" length="9.03" shape="139.60,645.20 142.05,644.85 143.80,643.80 144.85,642.05 145.20,639.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="20.80" shape="139.60,645.20 160.40,645.20"/>
        <lane id=":A2_13_1" index="1" speed="13.89" length="20.80" shape="139.60,648.40 160.40,648.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="9.26" length="19.35" shape="139.60,648.40 144.85,649.15 148.60,651.40 150.85,655.15 151.60,660.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="395.20,160.40 394.85,157.95 393.80,156.20 392.05,155.15 389.60,154.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="20.80" shape="395.20,160.40 395.20,139.60"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="20.80" shape="398.40,160.40 398.40,139.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="9.26" length="5.01" shape="398.40,160.40 399.11,155.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="9.26" length="14.34" shape="399.11,155.44 399.15,155.15 401.40,151.40 405.15,149.15 410.40,148.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="6.51" length="9.03" shape="410.40,154.80 407.95,155.15 406.20,156.20 405.15,157.95 404.80,160.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="20.80" shape="410.40,154.80 389.60,154.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="20.80" shape="410.40,151.60 389.60,151.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.26" length="19.35" shape="410.40,151.60 405.15,150.85 401.40,148.60 399.15,144.85 398.40,139.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="6.51" length="9.03" shape="404.80,139.60 405.15,142.05 406.20,143.80 407.95,144.85 410.40,145.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="13.89" length="20.80" shape="404.80,139.60 404.80,160.40"/>
        <lane id=":B0_9_1" index="1" speed="13.89" length="20.80" shape="401.60,139.60 401.60,160.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="9.26" length="5.01" shape="401.60,139.60 400.89,144.56"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="9.26" length="14.34" shape="400.89,144.56 400.85,144.85 398.60,148.60 394.85,150.85 389.60,151.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="6.51" length="9.03" shape="389.60,145.20 392.05,144.85 393.80,143.80 394.85,142.05 395.20,139.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="20.80" shape="389.60,145.20 410.40,145.20"/>
        <lane id=":B0_13_1" index="1" speed="13.89" length="20.80" shape="389.60,148.40 410.40,148.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="9.26" length="19.35" shape="389.60,148.40 394.85,149.15 398.60,151.40 400.85,155.15 401.60,160.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" shape="410.40,401.60 405.44,400.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="405.44,400.89 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="404.80,389.60 405.15,392.05 406.20,393.80 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="389.60,395.20 392.05,394.85 393.80,393.80 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="395.20,660.40 394.85,657.95 393.80,656.20 392.05,655.15 389.60,654.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="395.20,660.40 395.20,639.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="398.40,660.40 398.40,639.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="398.40,660.40 399.11,655.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" shape="399.11,655.44 399.15,655.15 401.40,651.40 405.15,649.15 410.40,648.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="410.40,654.80 407.95,655.15 406.20,656.20 405.15,657.95 404.80,660.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" shape="410.40,654.80 389.60,654.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" shape="410.40,651.60 389.60,651.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="19.35" shape="410.40,651.60 405.15,650.85 401.40,648.60 399.15,644.85 398.40,639.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="404.80,639.60 405.15,642.05 406.20,643.80 407.95,644.85 410.40,645.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" shape="404.80,639.60 404.80,660.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" shape="401.60,639.60 401.60,660.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" shape="401.60,639.60 400.89,644.56"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" shape="400.89,644.56 400.85,644.85 398.60,648.60 394.85,650.85 389.60,651.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="389.60,645.20 392.05,644.85 393.80,643.80 394.85,642.05 395.20,639.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" shape="389.60,645.20 410.40,645.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" shape="389.60,648.40 410.40,648.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="19.35" shape="389.60,648.40 394.85,649.15 398.60,651.40 400.85,655.15 401.60,660.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="645.20,160.40 644.85,157.95 643.80,156.20 642.05,155.15 639.60,154.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="20.80" shape="645.20,160.40 645.20,139.60"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="20.80" shape="648.40,160.40 648.40,139.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="9.26" length="5.01" shape="648.40,160.40 649.11,155.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="9.26" length="14.34" shape="649.11,155.44 649.15,155.15 651.40,151.40 655.15,149.15 660.40,148.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="6.51" length="9.03" shape="660.40,154.80 657.95,155.15 656.20,156.20 655.15,157.95 654.80,160.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="20.80" shape="660.40,154.80 639.60,154.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="20.80" shape="660.40,151.60 639.60,151.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="9.26" length="19.35" shape="660.40,151.60 655.15,150.85 651.40,148.60 649.15,144.85 648.40,139.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="6.51" length="9.03" shape="654.80,139.60 655.15,142.05 656.20,143.80 657.95,144.85 660.40,145.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="13.89" length="20.80" shape="654.80,139.60 654.80,160.40"/>
        <lane id=":C0_9_1" index="1" speed="13.89" length="20.80" shape="651.60,139.60 651.60,160.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="9.26" length="5.01" shape="651.60,139.60 650.89,144.56"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="9.26" length="14.34" shape="650.89,144.56 650.85,144.85 648.60,148.60 644.85,150.85 639.60,151.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="6.51" length="9.03" shape="639.60,145.20 642.05,144.85 643.80,143.80 644.85,142.05 645.20,139.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="13.89" length="20.80" shape="639.60,145.20 660.40,145.20"/>
        <lane id=":C0_13_1" index="1" speed="13.89" length="20.80" shape="639.60,148.40 660.40,148.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="9.26" length="19.35" shape="639.60,148.40 644.85,149.15 648.60,151.40 650.85,155.15 651.60,160.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="645.20,410.40 644.85,407.95 643.80,406.20 642.05,405.15 639.60,404.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="645.20,410.40 645.20,389.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="648.40,410.40 648.40,389.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="648.40,410.40 649.11,405.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" shape="649.11,405.44 649.15,405.15 651.40,401.40 655.15,399.15 660.40,398.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="660.40,404.80 657.95,405.15 656.20,406.20 655.15,407.95 654.80,410.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" shape="660.40,404.80 639.60,404.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" shape="660.40,401.60 639.60,401.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="5.01" shape="660.40,401.60 655.44,400.89"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" shape="655.44,400.89 655.15,400.85 651.40,398.60 649.15,394.85 648.40,389.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" shape="654.80,389.60 655.15,392.05 656.20,393.80 657.95,394.85 660.40,395.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" shape="654.80,389.60 654.80,410.40"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" shape="651.60,389.60 651.60,410.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" shape="651.60,389.60 650.89,394.56"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="14.34" shape="650.89,394.56 650.85,394.85 648.60,398.60 644.85,400.85 639.60,401.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="639.60,395.20 642.05,394.85 643.80,393.80 644.85,392.05 645.20,389.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" shape="639.60,395.20 660.40,395.20"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" shape="639.60,398.40 660.40,398.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="5.01" shape="639.60,398.40 644.56,399.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.26" length="14.34" shape="644.56,399.11 644.85,399.15 648.60,401.40 650.85,405.15 651.60,410.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="645.20,660.40 644.85,657.95 643.80,656.20 642.05,655.15 639.60,654.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="645.20,660.40 645.20,639.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="648.40,660.40 648.40,639.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="648.40,660.40 649.11,655.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" shape="649.11,655.44 649.15,655.15 651.40,651.40 655.15,649.15 660.40,648.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="660.40,654.80 657.95,655.15 656.20,656.20 655.15,657.95 654.80,660.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" shape="660.40,654.80 639.60,654.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" shape="660.40,651.60 639.60,651.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="19.35" shape="660.40,651.60 655.15,650.85 651.40,648.60 649.15,644.85 648.40,639.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="654.80,639.60 655.15,642.05 656.20,643.80 657.95,644.85 660.40,645.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" shape="654.80,639.60 654.80,660.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" shape="651.60,639.60 651.60,660.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" shape="651.60,639.60 650.89,644.56"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" shape="650.89,644.56 650.85,644.85 648.60,648.60 644.85,650.85 639.60,651.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="639.60,645.20 642.05,644.85 643.80,643.80 644.85,642.05 645.20,639.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" shape="639.60,645.20 660.40,645.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" shape="639.60,648.40 660.40,648.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="19.35" shape="639.60,648.40 644.85,649.15 648.60,651.40 650.85,655.15 651.60,660.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="895.20,160.40 894.85,157.95 893.80,156.20 892.05,155.15 889.60,154.80"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="20.80" shape="895.20,160.40 895.20,139.60"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="20.80" shape="898.40,160.40 898.40,139.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="9.26" length="5.01" shape="898.40,160.40 899.11,155.44"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="9.26" length="14.34" shape="899.11,155.44 899.15,155.15 901.40,151.40 905.15,149.15 910.40,148.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="6.51" length="9.03" shape="910.40,154.80 907.95,155.15 906.20,156.20 905.15,157.95 904.80,160.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="20.80" shape="910.40,154.80 889.60,154.80"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="20.80" shape="910.40,151.60 889.60,151.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="9.26" length="19.35" shape="910.40,151.60 905.15,150.85 901.40,148.60 899.15,144.85 898.40,139.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="6.51" length="9.03" shape="904.80,139.60 905.15,142.05 906.20,143.80 907.95,144.85 910.40,145.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="13.89" length="20.80" shape="904.80,139.60 904.80,160.40"/>
        <lane id=":D0_9_1" index="1" speed="13.89" length="20.80" shape="901.60,139.60 901.60,160.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="9.26" length="5.01" shape="901.60,139.60 900.89,144.56"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" speed="9.26" length="14.34" shape="900.89,144.56 900.85,144.85 898.60,148.60 894.85,150.85 889.60,151.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="6.51" length="9.03" shape="889.60,145.20 892.05,144.85 893.80,143.80 894.85,142.05 895.20,139.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="13.89" length="20.80" shape="889.60,145.20 910.40,145.20"/>
        <lane id=":D0_13_1" index="1" speed="13.89" length="20.80" shape="889.60,148.40 910.40,148.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="9.26" length="19.35" shape="889.60,148.40 894.85,149.15 898.60,151.40 900.85,155.15 901.60,160.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="895.20,410.40 894.85,407.95 893.80,406.20 892.05,405.15 889.60,404.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" shape="895.20,410.40 895.20,389.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" shape="898.40,410.40 898.40,389.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" shape="898.40,410.40 899.11,405.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.26" length="14.34" shape="899.11,405.44 899.15,405.15 901.40,401.40 905.15,399.15 910.40,398.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" shape="910.40,404.80 907.95,405.15 906.20,406.20 905.15,407.95 904.80,410.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="20.80" shape="910.40,404.80 889.60,404.80"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="20.80" shape="910.40,401.60 889.60,401.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.26" length="5.01" shape="910.40,401.60 905.44,400.89"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.26" length="14.34" shape="905.44,400.89 905.15,400.85 901.40,398.60 899.15,394.85 898.40,389.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" shape="904.80,389.60 905.15,392.05 906.20,393.80 907.95,394.85 910.40,395.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="20.80" shape="904.80,389.60 904.80,410.40"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="20.80" shape="901.60,389.60 901.60,410.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.26" length="5.01" shape="901.60,389.60 900.89,394.56"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="14.34" shape="900.89,394.56 900.85,394.85 898.60,398.60 894.85,400.85 889.60,401.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" shape="889.60,395.20 892.05,394.85 893.80,393.80 894.85,392.05 895.20,389.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="20.80" shape="889.60,395.20 910.40,395.20"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="20.80" shape="889.60,398.40 910.40,398.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.26" length="5.01" shape="889.60,398.40 894.56,399.11"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="9.26" length="14.34" shape="894.56,399.11 894.85,399.15 898.60,401.40 900.85,405.15 901.60,410.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="895.20,660.40 894.85,657.95 893.80,656.20 892.05,655.15 889.60,654.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="895.20,660.40 895.20,639.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" shape="898.40,660.40 898.40,639.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" shape="898.40,660.40 899.11,655.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.26" length="14.34" shape="899.11,655.44 899.15,655.15 901.40,651.40 905.15,649.15 910.40,648.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" shape="910.40,654.80 907.95,655.15 906.20,656.20 905.15,657.95 904.80,660.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="20.80" shape="910.40,654.80 889.60,654.80"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="20.80" shape="910.40,651.60 889.60,651.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.26" length="19.35" shape="910.40,651.60 905.15,650.85 901.40,648.60 899.15,644.85 898.40,639.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" shape="904.80,639.60 905.15,642.05 906.20,643.80 907.95,644.85 910.40,645.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="20.80" shape="904.80,639.60 904.80,660.40"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="20.80" shape="901.60,639.60 901.60,660.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.26" length="5.01" shape="901.60,639.60 900.89,644.56"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.26" length="14.34" shape="900.89,644.56 900.85,644.85 898.60,648.60 894.85,650.85 889.60,651.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" shape="889.60,645.20 892.05,644.85 893.80,643.80 894.85,642.05 895.20,639.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="20.80" shape="889.60,645.20 910.40,645.20"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="20.80" shape="889.60,648.40 910.40,648.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.26" length="19.35" shape="889.60,648.40 894.85,649.15 898.60,651.40 900.85,655.15 901.60,660.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="1145.20,160.40 1144.85,157.95 1143.80,156.20 1142.05,155.15 1139.60,154.80"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="20.80" shape="1145.20,160.40 1145.20,139.60"/>
        <lane id=":E0_1_1" index="1" speed="13.89" length="20.80" shape="1148.40,160.40 1148.40,139.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="9.26" length="5.01" shape="1148.40,160.40 1149.11,155.44"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" speed="9.26" length="14.34" shape="1149.11,155.44 1149.15,155.15 1151.40,151.40 1155.15,149.15 1160.40,148.40"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="6.51" length="9.03" shape="1160.40,154.80 1157.95,155.15 1156.20,156.20 1155.15,157.95 1154.80,160.40"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="13.89" length="20.80" shape="1160.40,154.80 1139.60,154.80"/>
        <lane id=":E0_5_1" index="1" speed="13.89" length="20.80" shape="1160.40,151.60 1139.60,151.60"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="9.26" length="19.35" shape="1160.40,151.60 1155.15,150.85 1151.40,148.60 1149.15,144.85 1148.40,139.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="6.51" length="9.03" shape="1154.80,139.60 1155.15,142.05 1156.20,143.80 1157.95,144.85 1160.40,145.20"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="13.89" length="20.80" shape="1154.80,139.60 1154.80,160.40"/>
        <lane id=":E0_9_1" index="1" speed="13.89" length="20.80" shape="1151.60,139.60 1151.60,160.40"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="9.26" length="5.01" shape="1151.60,139.60 1150.89,144.56"/>
    </edge>
    <edge id=":E0_17" function="internal">
        <lane id=":E0_17_0" index="0" speed="9.26" length="14.34" shape="1150.89,144.56 1150.85,144.85 1148.60,148.60 1144.85,150.85 1139.60,151.60"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="6.51" length="9.03" shape="1139.60,145.20 1142.05,144.85 1143.80,143.80 1144.85,142.05 1145.20,139.60"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="13.89" length="20.80" shape="1139.60,145.20 1160.40,145.20"/>
        <lane id=":E0_13_1" index="1" speed="13.89" length="20.80" shape="1139.60,148.40 1160.40,148.40"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="9.26" length="19.35" shape="1139.60,148.40 1144.85,149.15 1148.60,151.40 1150.85,155.15 1151.60,160.40"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="1145.20,410.40 1144.85,407.95 1143.80,406.20 1142.05,405.15 1139.60,404.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" shape="1145.20,410.40 1145.20,389.60"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" shape="1148.40,410.40 1148.40,389.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.26" length="5.01" shape="1148.40,410.40 1149.11,405.44"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.26" length="14.34" shape="1149.11,405.44 1149.15,405.15 1151.40,401.40 1155.15,399.15 1160.40,398.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.51" length="9.03" shape="1160.40,404.80 1157.95,405.15 1156.20,406.20 1155.15,407.95 1154.80,410.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="20.80" shape="1160.40,404.80 1139.60,404.80"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="20.80" shape="1160.40,401.60 1139.60,401.60"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="9.26" length="19.35" shape="1160.40,401.60 1155.15,400.85 1151.40,398.60 1149.15,394.85 1148.40,389.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.51" length="9.03" shape="1154.80,389.60 1155.15,392.05 1156.20,393.80 1157.95,394.85 1160.40,395.20"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="20.80" shape="1154.80,389.60 1154.80,410.40"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="20.80" shape="1151.60,389.60 1151.60,410.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.26" length="5.01" shape="1151.60,389.60 1150.89,394.56"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="9.26" length="14.34" shape="1150.89,394.56 1150.85,394.85 1148.60,398.60 1144.85,400.85 1139.60,401.60"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="6.51" length="9.03" shape="1139.60,395.20 1142.05,394.85 1143.80,393.80 1144.85,392.05 1145.20,389.60"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="20.80" shape="1139.60,395.20 1160.40,395.20"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="20.80" shape="1139.60,398.40 1160.40,398.40"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="9.26" length="19.35" shape="1139.60,398.40 1144.85,399.15 1148.60,401.40 1150.85,405.15 1151.60,410.40"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="1145.20,660.40 1144.85,657.95 1143.80,656.20 1142.05,655.15 1139.60,654.80"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" shape="1145.20,660.40 1145.20,639.60"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" shape="1148.40,660.40 1148.40,639.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.26" length="5.01" shape="1148.40,660.40 1149.11,655.44"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="9.26" length="14.34" shape="1149.11,655.44 1149.15,655.15 1151.40,651.40 1155.15,649.15 1160.40,648.40"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="9.03" shape="1160.40,654.80 1157.95,655.15 1156.20,656.20 1155.15,657.95 1154.80,660.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="20.80" shape="1160.40,654.80 1139.60,654.80"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="20.80" shape="1160.40,651.60 1139.60,651.60"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="9.26" length="19.35" shape="1160.40,651.60 1155.15,650.85 1151.40,648.60 1149.15,644.85 1148.40,639.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.51" length="9.03" shape="1154.80,639.60 1155.15,642.05 1156.20,643.80 1157.95,644.85 1160.40,645.20"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="20.80" shape="1154.80,639.60 1154.80,660.40"/>
        <lane id=":E2_9_1" index="1" speed="13.89" length="20.80" shape="1151.60,639.60 1151.60,660.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.26" length="5.01" shape="1151.60,639.60 1150.89,644.56"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" speed="9.26" length="14.34" shape="1150.89,644.56 1150.85,644.85 1148.60,648.60 1144.85,650.85 1139.60,651.60"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="6.51" length="9.03" shape="1139.60,645.20 1142.05,644.85 1143.80,643.80 1144.85,642.05 1145.20,639.60"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="13.89" length="20.80" shape="1139.60,645.20 1160.40,645.20"/>
        <lane id=":E2_13_1" index="1" speed="13.89" length="20.80" shape="1139.60,648.40 1160.40,648.40"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="9.26" length="19.35" shape="1139.60,648.40 1144.85,649.15 1148.60,651.40 1150.85,655.15 1151.60,660.40"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="229.20" shape="154.80,160.40 154.80,389.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="229.20" shape="151.60,160.40 151.60,389.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="229.20" shape="160.40,145.20 389.60,145.20"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="229.20" shape="160.40,148.40 389.60,148.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="139.60" shape="145.20,139.60 145.20,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="139.60" shape="148.40,139.60 148.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="139.60" shape="139.60,154.80 0.00,154.80"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="139.60" shape="139.60,151.60 0.00,151.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="229.20" shape="145.20,389.60 145.20,160.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="229.20" shape="148.40,389.60 148.40,160.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="229.20" shape="154.80,410.40 154.80,639.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="229.20" shape="151.60,410.40 151.60,639.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="229.20" shape="160.40,395.20 389.60,395.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="229.20" shape="160.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="139.60" shape="139.60,404.80 0.00,404.80"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="139.60" shape="139.60,401.60 0.00,401.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="229.20" shape="145.20,639.60 145.20,410.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="229.20" shape="148.40,639.60 148.40,410.40"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="229.20" shape="160.40,645.20 389.60,645.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="229.20" shape="160.40,648.40 389.60,648.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="139.60" shape="139.60,654.80 0.00,654.80"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="139.60" shape="139.60,651.60 0.00,651.60"/>
    </edge>
    <edge id="A2top0" from="A2" to="top0" priority="-1">
        <lane id="A2top0_0" index="0" speed="13.89" length="139.60" shape="154.80,660.40 154.80,800.00"/>
        <lane id="A2top0_1" index="1" speed="13.89" length="139.60" shape="151.60,660.40 151.60,800.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="229.20" shape="389.60,154.80 160.40,154.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="229.20" shape="389.60,151.60 160.40,151.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="229.20" shape="404.80,160.40 404.80,389.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="229.20" shape="401.60,160.40 401.60,389.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="229.20" shape="410.40,145.20 639.60,145.20"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="229.20" shape="410.40,148.40 639.60,148.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="139.60" shape="395.20,139.60 395.20,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="139.60" shape="398.40,139.60 398.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="229.20" shape="389.60,404.80 160.40,404.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="229.20" shape="389.60,401.60 160.40,401.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="229.20" shape="395.20,389.60 395.20,160.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="229.20" shape="398.40,389.60 398.40,160.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="229.20" shape="404.80,410.40 404.80,639.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="229.20" shape="401.60,410.40 401.60,639.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="229.20" shape="410.40,395.20 639.60,395.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="229.20" shape="410.40,398.40 639.60,398.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="229.20" shape="389.60,654.80 160.40,654.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="229.20" shape="389.60,651.60 160.40,651.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="229.20" shape="395.20,639.60 395.20,410.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="229.20" shape="398.40,639.60 398.40,410.40"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="229.20" shape="410.40,645.20 639.60,645.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="229.20" shape="410.40,648.40 639.60,648.40"/>
    </edge>
    <edge id="B2top1" from="B2" to="top1" priority="-1">
        <lane id="B2top1_0" index="0" speed="13.89" length="139.60" shape="404.80,660.40 404.80,800.00"/>
        <lane id="B2top1_1" index="1" speed="13.89" length="139.60" shape="401.60,660.40 401.60,800.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="229.20" shape="639.60,154.80 410.40,154.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="229.20" shape="639.60,151.60 410.40,151.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="229.20" shape="654.80,160.40 654.80,389.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="229.20" shape="651.60,160.40 651.60,389.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="229.20" shape="660.40,145.20 889.60,145.20"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="229.20" shape="660.40,148.40 889.60,148.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="139.60" shape="645.20,139.60 645.20,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="139.60" shape="648.40,139.60 648.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="229.20" shape="639.60,404.80 410.40,404.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="229.20" shape="639.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="229.20" shape="645.20,389.60 645.20,160.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="229.20" shape="648.40,389.60 648.40,160.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="229.20" shape="654.80,410.40 654.80,639.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="229.20" shape="651.60,410.40 651.60,639.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="229.20" shape="660.40,395.20 889.60,395.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="229.20" shape="660.40,398.40 889.60,398.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="229.20" shape="639.60,654.80 410.40,654.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="229.20" shape="639.60,651.60 410.40,651.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="229.20" shape="645.20,639.60 645.20,410.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="229.20" shape="648.40,639.60 648.40,410.40"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="229.20" shape="660.40,645.20 889.60,645.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="229.20" shape="660.40,648.40 889.60,648.40"/>
    </edge>
    <edge id="C2top2" from="C2" to="top2" priority="-1">
        <lane id="C2top2_0" index="0" speed="13.89" length="139.60" shape="654.80,660.40 654.80,800.00"/>
        <lane id="C2top2_1" index="1" speed="13.89" length="139.60" shape="651.60,660.40 651.60,800.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="229.20" shape="889.60,154.80 660.40,154.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="229.20" shape="889.60,151.60 660.40,151.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="229.20" shape="904.80,160.40 904.80,389.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="229.20" shape="901.60,160.40 901.60,389.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="229.20" shape="910.40,145.20 1139.60,145.20"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="229.20" shape="910.40,148.40 1139.60,148.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="139.60" shape="895.20,139.60 895.20,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="139.60" shape="898.40,139.60 898.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="229.20" shape="889.60,404.80 660.40,404.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="229.20" shape="889.60,401.60 660.40,401.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="229.20" shape="895.20,389.60 895.20,160.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="229.20" shape="898.40,389.60 898.40,160.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="229.20" shape="904.80,410.40 904.80,639.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="229.20" shape="901.60,410.40 901.60,639.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="229.20" shape="910.40,395.20 1139.60,395.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="229.20" shape="910.40,398.40 1139.60,398.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="229.20" shape="889.60,654.80 660.40,654.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="229.20" shape="889.60,651.60 660.40,651.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="229.20" shape="895.20,639.60 895.20,410.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="229.20" shape="898.40,639.60 898.40,410.40"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="229.20" shape="910.40,645.20 1139.60,645.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="229.20" shape="910.40,648.40 1139.60,648.40"/>
    </edge>
    <edge id="D2top3" from="D2" to="top3" priority="-1">
        <lane id="D2top3_0" index="0" speed="13.89" length="139.60" shape="904.80,660.40 904.80,800.00"/>
        <lane id="D2top3_1" index="1" speed="13.89" length="139.60" shape="901.60,660.40 901.60,800.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="229.20" shape="1139.60,154.80 910.40,154.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="229.20" shape="1139.60,151.60 910.40,151.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="229.20" shape="1154.80,160.40 1154.80,389.60"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="229.20" shape="1151.60,160.40 1151.60,389.60"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="139.60" shape="1145.20,139.60 1145.20,0.00"/>
        <lane id="E0bottom4_1" index="1" speed="13.89" length="139.60" shape="1148.40,139.60 1148.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1">
        <lane id="E0right0_0" index="0" speed="13.89" length="139.60" shape="1160.40,145.20 1300.00,145.20"/>
        <lane id="E0right0_1" index="1" speed="13.89" length="139.60" shape="1160.40,148.40 1300.00,148.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="229.20" shape="1139.60,404.80 910.40,404.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="229.20" shape="1139.60,401.60 910.40,401.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="229.20" shape="1145.20,389.60 1145.20,160.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="229.20" shape="1148.40,389.60 1148.40,160.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="229.20" shape="1154.80,410.40 1154.80,639.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="229.20" shape="1151.60,410.40 1151.60,639.60"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1">
        <lane id="E1right1_0" index="0" speed="13.89" length="139.60" shape="1160.40,395.20 1300.00,395.20"/>
        <lane id="E1right1_1" index="1" speed="13.89" length="139.60" shape="1160.40,398.40 1300.00,398.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="229.20" shape="1139.60,654.80 910.40,654.80"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="229.20" shape="1139.60,651.60 910.40,651.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="229.20" shape="1145.20,639.60 1145.20,410.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="229.20" shape="1148.40,639.60 1148.40,410.40"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1">
        <lane id="E2right2_0" index="0" speed="13.89" length="139.60" shape="1160.40,645.20 1300.00,645.20"/>
        <lane id="E2right2_1" index="1" speed="13.89" length="139.60" shape="1160.40,648.40 1300.00,648.40"/>
    </edge>
    <edge id="E2top4" from="E2" to="top4" priority="-1">
        <lane id="E2top4_0" index="0" speed="13.89" length="139.60" shape="1154.80,660.40 1154.80,800.00"/>
        <lane id="E2top4_1" index="1" speed="13.89" length="139.60" shape="1151.60,660.40 1151.60,800.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="139.60" shape="154.80,0.00 154.80,139.60"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="139.60" shape="151.60,0.00 151.60,139.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="139.60" shape="404.80,0.00 404.80,139.60"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="139.60" shape="401.60,0.00 401.60,139.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="139.60" shape="654.80,0.00 654.80,139.60"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="139.60" shape="651.60,0.00 651.60,139.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="139.60" shape="904.80,0.00 904.80,139.60"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="139.60" shape="901.60,0.00 901.60,139.60"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="E0" priority="-1">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="139.60" shape="1154.80,0.00 1154.80,139.60"/>
        <lane id="bottom4E0_1" index="1" speed="13.89" length="139.60" shape="1151.60,0.00 1151.60,139.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="139.60" shape="0.00,145.20 139.60,145.20"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="139.60" shape="0.00,148.40 139.60,148.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="139.60" shape="0.00,395.20 139.60,395.20"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="139.60" shape="0.00,398.40 139.60,398.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="139.60" shape="0.00,645.20 139.60,645.20"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="139.60" shape="0.00,648.40 139.60,648.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="E0" priority="-1">
        <lane id="right0E0_0" index="0" speed="13.89" length="139.60" shape="1300.00,154.80 1160.40,154.80"/>
        <lane id="right0E0_1" index="1" speed="13.89" length="139.60" shape="1300.00,151.60 1160.40,151.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="E1" priority="-1">
        <lane id="right1E1_0" index="0" speed="13.89" length="139.60" shape="1300.00,404.80 1160.40,404.80"/>
        <lane id="right1E1_1" index="1" speed="13.89" length="139.60" shape="1300.00,401.60 1160.40,401.60"/>
    </edge>
    <edge id="right2E2" from="right2" to="E2" priority="-1">
        <lane id="right2E2_0" index="0" speed="13.89" length="139.60" shape="1300.00,654.80 1160.40,654.80"/>
        <lane id="right2E2_1" index="1" speed="13.89" length="139.60" shape="1300.00,651.60 1160.40,651.60"/>
    </edge>
    <edge id="top0A2" from="top0" to="A2" priority="-1">
        <lane id="top0A2_0" index="0" speed="13.89" length="139.60" shape="145.20,800.00 145.20,660.40"/>
        <lane id="top0A2_1" index="1" speed="13.89" length="139.60" shape="148.40,800.00 148.40,660.40"/>
    </edge>
    <edge id="top1B2" from="top1" to="B2" priority="-1">
        <lane id="top1B2_0" index="0" speed="13.89" length="139.60" shape="395.20,800.00 395.20,660.40"/>
        <lane id="top1B2_1" index="1" speed="13.89" length="139.60" shape="398.40,800.00 398.40,660.40"/>
    </edge>
    <edge id="top2C2" from="top2" to="C2" priority="-1">
        <lane id="top2C2_0" index="0" speed="13.89" length="139.60" shape="645.20,800.00 645.20,660.40"/>
        <lane id="top2C2_1" index="1" speed="13.89" length="139.60" shape="648.40,800.00 648.40,660.40"/>
    </edge>
    <edge id="top3D2" from="top3" to="D2" priority="-1">
        <lane id="top3D2_0" index="0" speed="13.89" length="139.60" shape="895.20,800.00 895.20,660.40"/>
        <lane id="top3D2_1" index="1" speed="13.89" length="139.60" shape="898.40,800.00 898.40,660.40"/>
    </edge>
    <edge id="top4E2" from="top4" to="E2" priority="-1">
        <lane id="top4E2_0" index="0" speed="13.89" length="139.60" shape="1145.20,800.00 1145.20,660.40"/>
        <lane id="top4E2_1" index="1" speed="13.89" length="139.60" shape="1148.40,800.00 1148.40,660.40"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="150.00" y="150.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 bottom0A0_0 bottom0A0_1 left0A0_0 left0A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_16_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_17_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_15_0" shape="143.60,160.40 156.40,160.40 156.84,158.18 157.40,157.40 158.18,156.84 159.18,156.51 160.40,156.40 160.40,143.60 158.18,143.16 157.40,142.60 156.84,141.82 156.51,140.82 156.40,139.60 143.60,139.60 143.16,141.82 142.60,142.60 141.82,143.16 140.82,143.49 139.60,143.60 139.60,156.40 141.82,156.84 142.60,157.40 143.16,158.18 143.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="150.00" y="400.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 left1A1_0 left1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_17_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_15_0" shape="143.60,410.40 156.40,410.40 156.84,408.18 157.40,407.40 158.18,406.84 159.18,406.51 160.40,406.40 160.40,393.60 158.18,393.16 157.40,392.60 156.84,391.82 156.51,390.82 156.40,389.60 143.60,389.60 143.16,391.82 142.60,392.60 141.82,393.16 140.82,393.49 139.60,393.60 139.60,406.40 141.82,406.84 142.60,407.40 143.16,408.18 143.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="150.00" y="650.00" incLanes="top0A2_0 top0A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 left2A2_0 left2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_17_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_15_0" shape="143.60,660.40 156.40,660.40 156.84,658.18 157.40,657.40 158.18,656.84 159.18,656.51 160.40,656.40 160.40,643.60 158.18,643.16 157.40,642.60 156.84,641.82 156.51,640.82 156.40,639.60 143.60,639.60 143.16,641.82 142.60,642.60 141.82,643.16 140.82,643.49 139.60,643.60 139.60,656.40 141.82,656.84 142.60,657.40 143.16,658.18 143.49,659.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="400.00" y="150.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 bottom1B0_0 bottom1B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_16_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_17_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_15_0" shape="393.60,160.40 406.40,160.40 406.84,158.18 407.40,157.40 408.18,156.84 409.18,156.51 410.40,156.40 410.40,143.60 408.18,143.16 407.40,142.60 406.84,141.82 406.51,140.82 406.40,139.60 393.60,139.60 393.16,141.82 392.60,142.60 391.82,143.16 390.82,143.49 389.60,143.60 389.60,156.40 391.82,156.84 392.60,157.40 393.16,158.18 393.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="400.00" y="400.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,393.16 407.40,392.60 406.84,391.82 406.51,390.82 406.40,389.60 393.60,389.60 393.16,391.82 392.60,392.60 391.82,393.16 390.82,393.49 389.60,393.60 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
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
    <junction id="B2" type="priority" x="400.00" y="650.00" incLanes="top1B2_0 top1B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_17_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_15_0" shape="393.60,660.40 406.40,660.40 406.84,658.18 407.40,657.40 408.18,656.84 409.18,656.51 410.40,656.40 410.40,643.60 408.18,643.16 407.40,642.60 406.84,641.82 406.51,640.82 406.40,639.60 393.60,639.60 393.16,641.82 392.60,642.60 391.82,643.16 390.82,643.49 389.60,643.60 389.60,656.40 391.82,656.84 392.60,657.40 393.16,658.18 393.49,659.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="650.00" y="150.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 bottom2C0_0 bottom2C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_16_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_17_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_15_0" shape="643.60,160.40 656.40,160.40 656.84,158.18 657.40,157.40 658.18,156.84 659.18,156.51 660.40,156.40 660.40,143.60 658.18,143.16 657.40,142.60 656.84,141.82 656.51,140.82 656.40,139.60 643.60,139.60 643.16,141.82 642.60,142.60 641.82,143.16 640.82,143.49 639.60,143.60 639.60,156.40 641.82,156.84 642.60,157.40 643.16,158.18 643.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="650.00" y="400.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="643.60,410.40 656.40,410.40 656.84,408.18 657.40,407.40 658.18,406.84 659.18,406.51 660.40,406.40 660.40,393.60 658.18,393.16 657.40,392.60 656.84,391.82 656.51,390.82 656.40,389.60 643.60,389.60 643.16,391.82 642.60,392.60 641.82,393.16 640.82,393.49 639.60,393.60 639.60,406.40 641.82,406.84 642.60,407.40 643.16,408.18 643.49,409.18">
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
    <junction id="C2" type="priority" x="650.00" y="650.00" incLanes="top2C2_0 top2C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_17_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_15_0" shape="643.60,660.40 656.40,660.40 656.84,658.18 657.40,657.40 658.18,656.84 659.18,656.51 660.40,656.40 660.40,643.60 658.18,643.16 657.40,642.60 656.84,641.82 656.51,640.82 656.40,639.60 643.60,639.60 643.16,641.82 642.60,642.60 641.82,643.16 640.82,643.49 639.60,643.60 639.60,656.40 641.82,656.84 642.60,657.40 643.16,658.18 643.49,659.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="900.00" y="150.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 bottom3D0_0 bottom3D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_16_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_17_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_15_0" shape="893.60,160.40 906.40,160.40 906.84,158.18 907.40,157.40 908.18,156.84 909.18,156.51 910.40,156.40 910.40,143.60 908.18,143.16 907.40,142.60 906.84,141.82 906.51,140.82 906.40,139.60 893.60,139.60 893.16,141.82 892.60,142.60 891.82,143.16 890.82,143.49 889.60,143.60 889.60,156.40 891.82,156.84 892.60,157.40 893.16,158.18 893.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="900.00" y="400.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="893.60,410.40 906.40,410.40 906.84,408.18 907.40,407.40 908.18,406.84 909.18,406.51 910.40,406.40 910.40,393.60 908.18,393.16 907.40,392.60 906.84,391.82 906.51,390.82 906.40,389.60 893.60,389.60 893.16,391.82 892.60,392.60 891.82,393.16 890.82,393.49 889.60,393.60 889.60,406.40 891.82,406.84 892.60,407.40 893.16,408.18 893.49,409.18">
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
    <junction id="D2" type="priority" x="900.00" y="650.00" incLanes="top3D2_0 top3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_17_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_15_0" shape="893.60,660.40 906.40,660.40 906.84,658.18 907.40,657.40 908.18,656.84 909.18,656.51 910.40,656.40 910.40,643.60 908.18,643.16 907.40,642.60 906.84,641.82 906.51,640.82 906.40,639.60 893.60,639.60 893.16,641.82 892.60,642.60 891.82,643.16 890.82,643.49 889.60,643.60 889.60,656.40 891.82,656.84 892.60,657.40 893.16,658.18 893.49,659.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E0" type="priority" x="1150.00" y="150.00" incLanes="E1E0_0 E1E0_1 right0E0_0 right0E0_1 bottom4E0_0 bottom4E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_16_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_17_0 :E0_12_0 :E0_13_0 :E0_13_1 :E0_15_0" shape="1143.60,160.40 1156.40,160.40 1156.84,158.18 1157.40,157.40 1158.18,156.84 1159.18,156.51 1160.40,156.40 1160.40,143.60 1158.18,143.16 1157.40,142.60 1156.84,141.82 1156.51,140.82 1156.40,139.60 1143.60,139.60 1143.16,141.82 1142.60,142.60 1141.82,143.16 1140.82,143.49 1139.60,143.60 1139.60,156.40 1141.82,156.84 1142.60,157.40 1143.16,158.18 1143.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E1" type="priority" x="1150.00" y="400.00" incLanes="E2E1_0 E2E1_1 right1E1_0 right1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_17_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_15_0" shape="1143.60,410.40 1156.40,410.40 1156.84,408.18 1157.40,407.40 1158.18,406.84 1159.18,406.51 1160.40,406.40 1160.40,393.60 1158.18,393.16 1157.40,392.60 1156.84,391.82 1156.51,390.82 1156.40,389.60 1143.60,389.60 1143.16,391.82 1142.60,392.60 1141.82,393.16 1140.82,393.49 1139.60,393.60 1139.60,406.40 1141.82,406.84 1142.60,407.40 1143.16,408.18 1143.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="1150.00" y="650.00" incLanes="top4E2_0 top4E2_1 right2E2_0 right2E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_16_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_17_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_15_0" shape="1143.60,660.40 1156.40,660.40 1156.84,658.18 1157.40,657.40 1158.18,656.84 1159.18,656.51 1160.40,656.40 1160.40,643.60 1158.18,643.16 1157.40,642.60 1156.84,641.82 1156.51,640.82 1156.40,639.60 1143.60,639.60 1143.16,641.82 1142.60,642.60 1141.82,643.16 1140.82,643.49 1139.60,643.60 1139.60,656.40 1141.82,656.84 1142.60,657.40 1143.16,658.18 1143.49,659.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="150.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="150.00,0.00 143.60,0.00 150.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="400.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="400.00,0.00 393.60,0.00 400.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="650.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="650.00,0.00 643.60,0.00 650.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="900.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="900.00,0.00 893.60,0.00 900.00,0.00" fringe="outer"/>
    <junction id="bottom4" type="dead_end" x="1150.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1" intLanes="" shape="1150.00,0.00 1143.60,0.00 1150.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="150.00" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,150.00 0.00,156.40 0.00,150.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="400.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,400.00 0.00,406.40 0.00,400.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="650.00" incLanes="A2left2_0 A2left2_1" intLanes="" shape="0.00,650.00 0.00,656.40 0.00,650.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="1300.00" y="150.00" incLanes="E0right0_0 E0right0_1" intLanes="" shape="1300.00,150.00 1300.00,143.60 1300.00,150.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="1300.00" y="400.00" incLanes="E1right1_0 E1right1_1" intLanes="" shape="1300.00,400.00 1300.00,393.60 1300.00,400.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="1300.00" y="650.00" incLanes="E2right2_0 E2right2_1" intLanes="" shape="1300.00,650.00 1300.00,643.60 1300.00,650.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="150.00" y="800.00" incLanes="A2top0_0 A2top0_1" intLanes="" shape="150.00,800.00 156.40,800.00 150.00,800.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="400.00" y="800.00" incLanes="B2top1_0 B2top1_1" intLanes="" shape="400.00,800.00 406.40,800.00 400.00,800.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="650.00" y="800.00" incLanes="C2top2_0 C2top2_1" intLanes="" shape="650.00,800.00 656.40,800.00 650.00,800.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="900.00" y="800.00" incLanes="D2top3_0 D2top3_1" intLanes="" shape="900.00,800.00 906.40,800.00 900.00,800.00" fringe="outer"/>
    <junction id="top4" type="dead_end" x="1150.00" y="800.00" incLanes="E2top4_0 E2top4_1" intLanes="" shape="1150.00,800.00 1156.40,800.00 1150.00,800.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="149.11" y="155.44" incLanes=":A0_3_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_17_0" type="internal" x="150.89" y="144.56" incLanes=":A0_11_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A1_16_0" type="internal" x="149.11" y="405.44" incLanes=":A1_3_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="150.89" y="394.56" incLanes=":A1_11_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A2_16_0" type="internal" x="149.11" y="655.44" incLanes=":A2_3_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="150.89" y="644.56" incLanes=":A2_11_0 top0A2_0 top0A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":B0_16_0" type="internal" x="399.11" y="155.44" incLanes=":B0_3_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_17_0" type="internal" x="400.89" y="144.56" incLanes=":B0_11_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B1_16_0" type="internal" x="399.11" y="405.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="405.44" y="400.89" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="400.89" y="394.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="394.56" y="399.11" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="399.11" y="655.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="400.89" y="644.56" incLanes=":B2_11_0 top1B2_0 top1B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":C0_16_0" type="internal" x="649.11" y="155.44" incLanes=":C0_3_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_17_0" type="internal" x="650.89" y="144.56" incLanes=":C0_11_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C1_16_0" type="internal" x="649.11" y="405.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="655.44" y="400.89" incLanes=":C1_7_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="650.89" y="394.56" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="644.56" y="399.11" incLanes=":C1_15_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="649.11" y="655.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="650.89" y="644.56" incLanes=":C2_11_0 top2C2_0 top2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":D0_16_0" type="internal" x="899.11" y="155.44" incLanes=":D0_3_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_17_0" type="internal" x="900.89" y="144.56" incLanes=":D0_11_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D1_16_0" type="internal" x="899.11" y="405.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="905.44" y="400.89" incLanes=":D1_7_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="900.89" y="394.56" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="894.56" y="399.11" incLanes=":D1_15_0 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":D2_16_0" type="internal" x="899.11" y="655.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="900.89" y="644.56" incLanes=":D2_11_0 top3D2_0 top3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":E0_16_0" type="internal" x="1149.11" y="155.44" incLanes=":E0_3_0 bottom4E0_0 bottom4E0_1" intLanes=":E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_17_0" type="internal" x="1150.89" y="144.56" incLanes=":E0_11_0 E1E0_0 E1E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_5_0 :E0_5_1 :E0_7_0 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E1_16_0" type="internal" x="1149.11" y="405.44" incLanes=":E1_3_0 E0E1_0 E0E1_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="1150.89" y="394.56" incLanes=":E1_11_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E2_16_0" type="internal" x="1149.11" y="655.44" incLanes=":E2_3_0 E1E2_0 E1E2_1" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_17_0" type="internal" x="1150.89" y="644.56" incLanes=":E2_11_0 top4E2_0 top4E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" dir="s" state="M"/>
    <connection from="A0A1" to="A1left1" fromLane="1" toLane="1" via=":A1_11_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_12_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_13_0" dir="s" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_1" dir="s" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_15_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" dir="r" state="M"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" dir="s" state="M"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" dir="s" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_3_0" dir="l" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2top0" fromLane="0" toLane="0" via=":A2_9_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2top0" fromLane="1" toLane="1" via=":A2_9_1" dir="s" state="M"/>
    <connection from="A1A2" to="A2left2" fromLane="1" toLane="1" via=":A2_11_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" dir="s" state="m"/>
    <connection from="A2B2" to="B2top1" fromLane="1" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_4_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_5_0" dir="s" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_1" dir="s" state="m"/>
    <connection from="B0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_7_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_12_0" dir="r" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_13_0" dir="s" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_13_1" dir="s" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_15_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_5_0" dir="s" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_5_1" dir="s" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_7_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" dir="s" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" dir="s" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_3_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2top1" fromLane="0" toLane="0" via=":B2_9_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2top1" fromLane="1" toLane="1" via=":B2_9_1" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2top0" fromLane="0" toLane="0" via=":A2_4_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_5_0" dir="s" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_1" dir="s" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_7_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" dir="s" state="m"/>
    <connection from="B2C2" to="C2top2" fromLane="1" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="m"/>
    <connection from="C0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_12_0" dir="r" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_13_0" dir="s" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_13_1" dir="s" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_15_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" dir="s" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" dir="s" state="M"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_3_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2top2" fromLane="0" toLane="0" via=":C2_9_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2top2" fromLane="1" toLane="1" via=":C2_9_1" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2top1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" dir="s" state="m"/>
    <connection from="C2D2" to="D2top3" fromLane="1" toLane="1" via=":D2_15_0" dir="l" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" dir="s" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" dir="s" state="m"/>
    <connection from="D0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_12_0" dir="r" state="m"/>
    <connection from="D0E0" to="E0right0" fromLane="0" toLane="0" via=":E0_13_0" dir="s" state="m"/>
    <connection from="D0E0" to="E0right0" fromLane="1" toLane="1" via=":E0_13_1" dir="s" state="m"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_15_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" dir="s" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" dir="s" state="M"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_3_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2top3" fromLane="0" toLane="0" via=":D2_9_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2top3" fromLane="1" toLane="1" via=":D2_9_1" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1right1" fromLane="0" toLane="0" via=":E1_13_0" dir="s" state="m"/>
    <connection from="D1E1" to="E1right1" fromLane="1" toLane="1" via=":E1_13_1" dir="s" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_15_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2top2" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" dir="r" state="m"/>
    <connection from="D2E2" to="E2right2" fromLane="0" toLane="0" via=":E2_13_0" dir="s" state="m"/>
    <connection from="D2E2" to="E2right2" fromLane="1" toLane="1" via=":E2_13_1" dir="s" state="m"/>
    <connection from="D2E2" to="E2top4" fromLane="1" toLane="1" via=":E2_15_0" dir="l" state="m"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" dir="r" state="m"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_5_0" dir="s" state="m"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_1" dir="s" state="m"/>
    <connection from="E0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_7_0" dir="l" state="m"/>
    <connection from="E0E1" to="E1right1" fromLane="0" toLane="0" via=":E1_8_0" dir="r" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_9_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_1" dir="s" state="M"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_11_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" dir="r" state="M"/>
    <connection from="E1E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" dir="s" state="M"/>
    <connection from="E1E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_1" dir="s" state="M"/>
    <connection from="E1E0" to="E0right0" fromLane="1" toLane="1" via=":E0_3_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2right2" fromLane="0" toLane="0" via=":E2_8_0" dir="r" state="M"/>
    <connection from="E1E2" to="E2top4" fromLane="0" toLane="0" via=":E2_9_0" dir="s" state="M"/>
    <connection from="E1E2" to="E2top4" fromLane="1" toLane="1" via=":E2_9_1" dir="s" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_11_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2top3" fromLane="0" toLane="0" via=":D2_4_0" dir="r" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" dir="s" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" dir="s" state="m"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" dir="s" state="M"/>
    <connection from="E2E1" to="E1right1" fromLane="1" toLane="1" via=":E1_3_0" dir="l" state="m"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_8_0" dir="r" state="M"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_1" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_11_0" dir="l" state="m"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" dir="r" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_1" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_11_0" dir="l" state="m"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" dir="r" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_1" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_11_0" dir="l" state="m"/>
    <connection from="bottom3D0" to="D0E0" fromLane="0" toLane="0" via=":D0_8_0" dir="r" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_9_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_1" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0C0" fromLane="1" toLane="1" via=":D0_11_0" dir="l" state="m"/>
    <connection from="bottom4E0" to="E0right0" fromLane="0" toLane="0" via=":E0_8_0" dir="r" state="M"/>
    <connection from="bottom4E0" to="E0E1" fromLane="0" toLane="0" via=":E0_9_0" dir="s" state="M"/>
    <connection from="bottom4E0" to="E0E1" fromLane="1" toLane="1" via=":E0_9_1" dir="s" state="M"/>
    <connection from="bottom4E0" to="E0D0" fromLane="1" toLane="1" via=":E0_11_0" dir="l" state="m"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" dir="r" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_13_0" dir="s" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_13_1" dir="s" state="m"/>
    <connection from="left0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_15_0" dir="l" state="m"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" dir="r" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" dir="s" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" dir="s" state="m"/>
    <connection from="left1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_15_0" dir="l" state="m"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" dir="r" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_13_0" dir="s" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_1" dir="s" state="m"/>
    <connection from="left2A2" to="A2top0" fromLane="1" toLane="1" via=":A2_15_0" dir="l" state="m"/>
    <connection from="right0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_4_0" dir="r" state="m"/>
    <connection from="right0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_5_0" dir="s" state="m"/>
    <connection from="right0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_5_1" dir="s" state="m"/>
    <connection from="right0E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_7_0" dir="l" state="m"/>
    <connection from="right1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" dir="r" state="m"/>
    <connection from="right1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" dir="s" state="m"/>
    <connection from="right1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" dir="s" state="m"/>
    <connection from="right1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_7_0" dir="l" state="m"/>
    <connection from="right2E2" to="E2top4" fromLane="0" toLane="0" via=":E2_4_0" dir="r" state="m"/>
    <connection from="right2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" dir="s" state="m"/>
    <connection from="right2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_1" dir="s" state="m"/>
    <connection from="right2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_0" dir="l" state="m"/>
    <connection from="top0A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" dir="r" state="M"/>
    <connection from="top0A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" dir="s" state="M"/>
    <connection from="top0A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" dir="s" state="M"/>
    <connection from="top0A2" to="A2B2" fromLane="1" toLane="1" via=":A2_3_0" dir="l" state="m"/>
    <connection from="top1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="top1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="top1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="M"/>
    <connection from="top1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="top2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="top2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="top2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" dir="s" state="M"/>
    <connection from="top2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="top3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="top3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="top3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" dir="s" state="M"/>
    <connection from="top3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" dir="l" state="m"/>
    <connection from="top4E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="M"/>
    <connection from="top4E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>
    <connection from="top4E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" dir="s" state="M"/>
    <connection from="top4E2" to="E2right2" fromLane="1" toLane="1" via=":E2_3_0" dir="l" state="m"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_8" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="1" via=":E0_16_0" dir="l" state="m"/>
    <connection from=":E0_16" to="E0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_7" to="E0bottom4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_8" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_11" to="E0D0" fromLane="0" toLane="1" via=":E0_17_0" dir="l" state="m"/>
    <connection from=":E0_17" to="E0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_12" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2right2" fromLane="0" toLane="1" via=":E2_16_0" dir="l" state="m"/>
    <connection from=":E2_16" to="E2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_8" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_9" to="E2top4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_15" to="E2top4" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
