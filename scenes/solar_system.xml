<!-- The solar system: written by tools/make_solar_system from real data; edit the table
     there and regenerate rather than editing this file.
     Compressed scales: planet radius = 0.6 * sqrt(r / r_Earth); Sun radius 3.0;
     orbit = 3.0 + 3 + 6 * sqrt(a) (a in AU); orbital period = 30 s * sqrt(T / 1 year);
     spin period = 4 s * (day / 24 h)^0.35; moon orbit = planet radius * (1.6 + 0.9 ln(a / r)).
     Axial tilts are real. Retrograde spins and orbits turn about -Y. -->
<world>
    <window width="1280" height="720" />
    <camera>
        <position x="0" y="30" z="46" />
        <lookAt x="0" y="-5" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="55" near="0.5" far="2000" />
    </camera>
    <skybox file="../textures/starfield.png" /> <!-- tools/texgen's stars, behind everything -->
    <lights>
        <light type="point" posx="0" posy="0" posz="0" /> <!-- the Sun -->
    </lights>
    <group> <!-- the Sun: emissive, its texture shows at full brightness -->
        <transform>
            <rotate time="25" x="0" y="1" z="0" />
            <scale x="3.0" y="3.0" z="3.0" />
        </transform>
        <models>
            <model primitive="sphere" radius="1" slices="48" stacks="24">
                <texture file="../textures/sun.png" />
                <color> <diffuse R="0" G="0" B="0" /> <ambient R="0" G="0" B="0" />
                       <emissive R="255" G="255" B="255" /> </color>
            </model>
        </models>
    </group>
    <group> <!-- Mercury: 2439.7 km, 0.387 AU, 87.97 d orbit, 1407.6 h day, 0.03 deg tilt -->
        <transform>
            <rotate angle="116.6" x="0" y="1" z="0" />
            <rotate time="14.72" x="0" y="1" z="0" />
            <translate x="9.733" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="0.03" x="0" y="0" z="1" />
                <rotate time="16.63" x="0" y="1" z="0" />
                <scale x="0.3713" y="0.3713" z="0.3713" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/mercury.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- Venus: 6051.8 km, 0.723 AU, 224.7 d orbit, -5832.5 h day, 2.64 deg tilt -->
        <transform>
            <rotate angle="54.31" x="0" y="1" z="0" />
            <rotate time="23.53" x="0" y="1" z="0" />
            <translate x="11.1" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="2.64" x="0" y="0" z="1" />
                <rotate time="27.35" x="0" y="-1" z="0" />
                <scale x="0.5848" y="0.5848" z="0.5848" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/venus.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- Earth: 6371.0 km, 1.0 AU, 365.26 d orbit, 23.93 h day, 23.44 deg tilt -->
        <transform>
            <rotate angle="234.3" x="0" y="1" z="0" />
            <rotate time="30" x="0" y="1" z="0" />
            <translate x="12" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="23.44" x="0" y="0" z="1" />
                <rotate time="3.996" x="0" y="1" z="0" />
                <scale x="0.6" y="0.6" z="0.6" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/earth.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Moon: 1737.4 km, orbit 384400 km, 27.32 d -->
            <transform>
                <rotate angle="26.08" x="0" y="1" z="0" />
                <rotate time="4.923" x="0" y="1" z="0" />
                <translate x="3.174" y="0" z="0" />
                <scale x="0.188" y="0.188" z="0.188" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- Mars: 3389.5 km, 1.524 AU, 686.98 d orbit, 24.62 h day, 25.19 deg tilt -->
        <transform>
            <rotate angle="192.9" x="0" y="1" z="0" />
            <rotate time="41.14" x="0" y="1" z="0" />
            <translate x="13.41" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="25.19" x="0" y="0" z="1" />
                <rotate time="4.036" x="0" y="1" z="0" />
                <scale x="0.4376" y="0.4376" z="0.4376" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/mars.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Phobos: 11.3 km, orbit 9376 km, 0.32 d -->
            <transform>
                <rotate angle="131.6" x="0" y="1" z="0" />
                <rotate time="0.5328" x="0" y="1" z="0" />
                <translate x="1.101" y="0" z="0" />
                <scale x="0.05" y="0.05" z="0.05" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Deimos: 6.2 km, orbit 23463 km, 1.26 d -->
            <transform>
                <rotate angle="20.88" x="0" y="1" z="0" />
                <rotate time="1.057" x="0" y="1" z="0" />
                <translate x="1.462" y="0" z="0" />
                <scale x="0.05" y="0.05" z="0.05" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- Jupiter: 69911.0 km, 5.203 AU, 4332.59 d orbit, 9.93 h day, 3.13 deg tilt -->
        <transform>
            <rotate angle="182.7" x="0" y="1" z="0" />
            <rotate time="103.3" x="0" y="1" z="0" />
            <translate x="19.69" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="3.13" x="0" y="0" z="1" />
                <rotate time="2.937" x="0" y="1" z="0" />
                <scale x="1.988" y="1.988" z="1.988" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/jupiter.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Io: 1821.6 km, orbit 421700 km, 1.77 d -->
            <transform>
                <rotate angle="13.5" x="0" y="1" z="0" />
                <rotate time="1.253" x="0" y="1" z="0" />
                <translate x="6.395" y="0" z="0" />
                <scale x="0.1925" y="0.1925" z="0.1925" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Europa: 1560.8 km, orbit 671034 km, 3.55 d -->
            <transform>
                <rotate angle="156.1" x="0" y="1" z="0" />
                <rotate time="1.775" x="0" y="1" z="0" />
                <translate x="7.226" y="0" z="0" />
                <scale x="0.1782" y="0.1782" z="0.1782" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Ganymede: 2634.1 km, orbit 1070412 km, 7.15 d -->
            <transform>
                <rotate angle="25.15" x="0" y="1" z="0" />
                <rotate time="2.518" x="0" y="1" z="0" />
                <translate x="8.061" y="0" z="0" />
                <scale x="0.2315" y="0.2315" z="0.2315" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Callisto: 2410.3 km, orbit 1882709 km, 16.69 d -->
            <transform>
                <rotate angle="32.66" x="0" y="1" z="0" />
                <rotate time="3.848" x="0" y="1" z="0" />
                <translate x="9.071" y="0" z="0" />
                <scale x="0.2214" y="0.2214" z="0.2214" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- Saturn: 58232.0 km, 9.537 AU, 10759.22 d orbit, 10.66 h day, 26.73 deg tilt -->
        <transform>
            <rotate angle="152.8" x="0" y="1" z="0" />
            <rotate time="162.8" x="0" y="1" z="0" />
            <translate x="24.53" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="26.73" x="0" y="0" z="1" />
                <rotate time="3.011" x="0" y="1" z="0" />
                <scale x="1.814" y="1.814" z="1.814" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/saturn.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- the rings, in the equatorial plane -->
            <transform>
                <rotate angle="26.73" x="0" y="0" z="1" />
            </transform>
            <models>
                <model primitive="ring" inner="2.267" outer="4.172" slices="96">
                    <texture file="../textures/ring.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="30" G="30" B="30" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Rhea: 763.8 km, orbit 527108 km, 4.52 d -->
            <transform>
                <rotate angle="297.7" x="0" y="1" z="0" />
                <rotate time="2.002" x="0" y="1" z="0" />
                <translate x="6.499" y="0" z="0" />
                <scale x="0.1246" y="0.1246" z="0.1246" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Titan: 2574.7 km, orbit 1221870 km, 15.95 d -->
            <transform>
                <rotate angle="44.57" x="0" y="1" z="0" />
                <rotate time="3.761" x="0" y="1" z="0" />
                <translate x="7.871" y="0" z="0" />
                <scale x="0.2289" y="0.2289" z="0.2289" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Iapetus: 734.5 km, orbit 3560820 km, 79.32 d -->
            <transform>
                <rotate angle="80.37" x="0" y="1" z="0" />
                <rotate time="8.388" x="0" y="1" z="0" />
                <translate x="9.618" y="0" z="0" />
                <scale x="0.1222" y="0.1222" z="0.1222" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- Uranus: 25362.0 km, 19.191 AU, 30688.5 d orbit, -17.24 h day, 97.77 deg tilt -->
        <transform>
            <rotate angle="225.9" x="0" y="1" z="0" />
            <rotate time="275" x="0" y="1" z="0" />
            <translate x="32.28" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="97.77" x="0" y="0" z="1" />
                <rotate time="3.563" x="0" y="-1" z="0" />
                <scale x="1.197" y="1.197" z="1.197" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/uranus.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Titania: 788.4 km, orbit 435910 km, 8.71 d -->
            <transform>
                <rotate angle="341.2" x="0" y="1" z="0" />
                <rotate time="2.78" x="0" y="1" z="0" />
                <translate x="4.98" y="0" z="0" />
                <scale x="0.1266" y="0.1266" z="0.1266" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Oberon: 761.4 km, orbit 583520 km, 13.46 d -->
            <transform>
                <rotate angle="207.8" x="0" y="1" z="0" />
                <rotate time="3.455" x="0" y="1" z="0" />
                <translate x="5.294" y="0" z="0" />
                <scale x="0.1245" y="0.1245" z="0.1245" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- Neptune: 24622.0 km, 30.069 AU, 60182.0 d orbit, 16.11 h day, 28.32 deg tilt -->
        <transform>
            <rotate angle="142.8" x="0" y="1" z="0" />
            <rotate time="385.1" x="0" y="1" z="0" />
            <translate x="38.9" y="0" z="0" />
        </transform>
        <group>
            <transform>
                <rotate angle="28.32" x="0" y="0" z="1" />
                <rotate time="3.479" x="0" y="1" z="0" />
                <scale x="1.18" y="1.18" z="1.18" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="32" stacks="16">
                    <texture file="../textures/neptune.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" />
                           <specular R="40" G="40" B="40" /> <shininess value="20" /> </color>
                </model>
            </models>
        </group>
        <group> <!-- Triton: 1353.4 km, orbit 354759 km, -5.88 d -->
            <transform>
                <rotate angle="351.5" x="0" y="1" z="0" />
                <rotate time="2.284" x="0" y="-1" z="0" />
                <translate x="4.719" y="0" z="0" />
                <scale x="0.1659" y="0.1659" z="0.1659" />
            </transform>
            <models>
                <model primitive="sphere" radius="1" slices="16" stacks="8">
                    <texture file="../textures/moon.png" />
                    <color> <diffuse R="255" G="255" B="255" /> <ambient R="10" G="10" B="10" /> </color>
                </model>
            </models>
        </group>
    </group>
    <group> <!-- the asteroid belt: 2000 rocks sharing three meshes, turning as one -->
        <transform>
            <rotate time="64.34" x="0" y="1" z="0" />
        </transform>
        <group> <transform> <rotate angle="16.77" x="0" y="1" z="0" /> <translate x="16.62" y="-0.04812" z="0" /> <rotate angle="209.4" x="0.2778" y="1" z="-0.2552" /> <scale x="0.04479" y="0.04688" z="0.04091" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.2" x="0" y="1" z="0" /> <translate x="15.03" y="0.1893" z="0" /> <rotate angle="113.1" x="0.1711" y="1" z="-0.09363" /> <scale x="0.03736" y="0.03956" z="0.04339" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.9" x="0" y="1" z="0" /> <translate x="16.49" y="-0.08249" z="0" /> <rotate angle="103.7" x="0.9603" y="1" z="-0.7639" /> <scale x="0.09308" y="0.08712" z="0.1043" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="150.5" x="0" y="1" z="0" /> <translate x="16.41" y="-0.2485" z="0" /> <rotate angle="275.2" x="0.1461" y="1" z="0.751" /> <scale x="0.05332" y="0.03305" z="0.0591" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="112.9" x="0" y="1" z="0" /> <translate x="16.29" y="-0.3823" z="0" /> <rotate angle="239.1" x="-0.8787" y="1" z="0.403" /> <scale x="0.09759" y="0.07926" z="0.0798" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="233" x="0" y="1" z="0" /> <translate x="16.89" y="-0.2576" z="0" /> <rotate angle="8.123" x="-0.07661" y="1" z="-0.6639" /> <scale x="0.09924" y="0.08597" z="0.1255" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="42.15" x="0" y="1" z="0" /> <translate x="15.02" y="0.02106" z="0" /> <rotate angle="161.7" x="0.09888" y="1" z="0.7668" /> <scale x="0.05821" y="0.05908" z="0.04661" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="294.9" x="0" y="1" z="0" /> <translate x="16.63" y="-0.183" z="0" /> <rotate angle="344.8" x="-0.6982" y="1" z="-0.6476" /> <scale x="0.06175" y="0.04837" z="0.08005" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.5" x="0" y="1" z="0" /> <translate x="15.37" y="-0.4647" z="0" /> <rotate angle="203.9" x="0.9062" y="1" z="0.381" /> <scale x="0.04471" y="0.04885" z="0.05865" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="185.6" x="0" y="1" z="0" /> <translate x="16.13" y="0.04404" z="0" /> <rotate angle="314.8" x="0.5957" y="1" z="-0.2152" /> <scale x="0.07387" y="0.0968" z="0.1178" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="143.6" x="0" y="1" z="0" /> <translate x="15.11" y="-0.0834" z="0" /> <rotate angle="18.93" x="-0.9995" y="1" z="-0.6975" /> <scale x="0.03801" y="0.03063" z="0.04164" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36.53" x="0" y="1" z="0" /> <translate x="15.63" y="-0.09376" z="0" /> <rotate angle="90.81" x="-0.3052" y="1" z="-0.2717" /> <scale x="0.05179" y="0.03577" z="0.03338" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="44.22" x="0" y="1" z="0" /> <translate x="16.6" y="0.3917" z="0" /> <rotate angle="95.31" x="0.6577" y="1" z="-0.6771" /> <scale x="0.06279" y="0.05354" z="0.07566" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="8.314" x="0" y="1" z="0" /> <translate x="16.8" y="-0.01698" z="0" /> <rotate angle="190.1" x="0.957" y="1" z="0.7267" /> <scale x="0.06898" y="0.07155" z="0.0627" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="250.6" x="0" y="1" z="0" /> <translate x="15.42" y="-0.1416" z="0" /> <rotate angle="80.3" x="0.623" y="1" z="0.9699" /> <scale x="0.1116" y="0.0998" z="0.09829" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="306.9" x="0" y="1" z="0" /> <translate x="16.51" y="0.1572" z="0" /> <rotate angle="128" x="-0.942" y="1" z="-0.9441" /> <scale x="0.13" y="0.0785" z="0.1149" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="100.6" x="0" y="1" z="0" /> <translate x="15.42" y="-0.3097" z="0" /> <rotate angle="131.3" x="-0.5591" y="1" z="-0.5463" /> <scale x="0.1013" y="0.07987" z="0.1022" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="70.81" x="0" y="1" z="0" /> <translate x="15.31" y="-0.8199" z="0" /> <rotate angle="235.1" x="0.5993" y="1" z="-0.8304" /> <scale x="0.1193" y="0.09003" z="0.09498" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="237.8" x="0" y="1" z="0" /> <translate x="16.72" y="0.1175" z="0" /> <rotate angle="288.3" x="0.9433" y="1" z="-0.2083" /> <scale x="0.06701" y="0.07602" z="0.07468" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="144.5" x="0" y="1" z="0" /> <translate x="16.79" y="-0.5709" z="0" /> <rotate angle="325.7" x="0.613" y="1" z="-0.7077" /> <scale x="0.0844" y="0.06849" z="0.08321" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.5" x="0" y="1" z="0" /> <translate x="16.86" y="-0.1789" z="0" /> <rotate angle="233.9" x="0.05316" y="1" z="0.8672" /> <scale x="0.06959" y="0.05414" z="0.1146" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="156.2" x="0" y="1" z="0" /> <translate x="16.64" y="-0.2715" z="0" /> <rotate angle="86.59" x="0.1729" y="1" z="-0.4813" /> <scale x="0.09453" y="0.08013" z="0.1001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="150.8" x="0" y="1" z="0" /> <translate x="15.16" y="0.2762" z="0" /> <rotate angle="330.4" x="0.003298" y="1" z="0.06365" /> <scale x="0.0853" y="0.07812" z="0.07737" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="188.5" x="0" y="1" z="0" /> <translate x="14.94" y="-0.1752" z="0" /> <rotate angle="62.04" x="-0.05301" y="1" z="0.4504" /> <scale x="0.06447" y="0.04789" z="0.0939" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="200.3" x="0" y="1" z="0" /> <translate x="15.55" y="-0.4427" z="0" /> <rotate angle="99.69" x="0.5445" y="1" z="0.01543" /> <scale x="0.08445" y="0.09113" z="0.0939" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.2" x="0" y="1" z="0" /> <translate x="16.42" y="-0.05127" z="0" /> <rotate angle="184.4" x="0.3855" y="1" z="-0.09531" /> <scale x="0.118" y="0.1032" z="0.1225" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="192" x="0" y="1" z="0" /> <translate x="15.86" y="0.5063" z="0" /> <rotate angle="339.6" x="0.68" y="1" z="-0.7257" /> <scale x="0.1504" y="0.08368" z="0.1231" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.78" x="0" y="1" z="0" /> <translate x="15.78" y="-0.195" z="0" /> <rotate angle="282.2" x="0.7941" y="1" z="-0.6911" /> <scale x="0.03929" y="0.02928" z="0.05126" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="257.8" x="0" y="1" z="0" /> <translate x="16.22" y="0.4515" z="0" /> <rotate angle="175.4" x="0.9797" y="1" z="0.6649" /> <scale x="0.1057" y="0.1247" z="0.1193" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="58.13" x="0" y="1" z="0" /> <translate x="15.76" y="0.567" z="0" /> <rotate angle="260" x="-0.961" y="1" z="0.1081" /> <scale x="0.07806" y="0.05861" z="0.077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="158.6" x="0" y="1" z="0" /> <translate x="14.94" y="-0.2398" z="0" /> <rotate angle="349.8" x="-0.7904" y="1" z="-0.4689" /> <scale x="0.06359" y="0.08559" z="0.101" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="14.25" x="0" y="1" z="0" /> <translate x="16.46" y="0.4267" z="0" /> <rotate angle="294.8" x="-0.4828" y="1" z="-0.7013" /> <scale x="0.05004" y="0.04947" z="0.08022" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="330.9" x="0" y="1" z="0" /> <translate x="16.04" y="-0.04645" z="0" /> <rotate angle="337.8" x="0.2689" y="1" z="0.6033" /> <scale x="0.05028" y="0.03479" z="0.03359" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="30.15" x="0" y="1" z="0" /> <translate x="16.61" y="-0.1442" z="0" /> <rotate angle="199.1" x="0.8533" y="1" z="-0.4643" /> <scale x="0.05601" y="0.03595" z="0.04156" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="46.52" x="0" y="1" z="0" /> <translate x="15.95" y="0.01223" z="0" /> <rotate angle="109.8" x="0.519" y="1" z="-0.4201" /> <scale x="0.03982" y="0.03712" z="0.04838" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="180" x="0" y="1" z="0" /> <translate x="15.26" y="0.1681" z="0" /> <rotate angle="263.9" x="0.1021" y="1" z="-0.6211" /> <scale x="0.05064" y="0.04987" z="0.05052" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.9" x="0" y="1" z="0" /> <translate x="16.77" y="0.5081" z="0" /> <rotate angle="182.4" x="0.3755" y="1" z="0.9649" /> <scale x="0.07866" y="0.07368" z="0.07383" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="123.4" x="0" y="1" z="0" /> <translate x="16.56" y="0.4007" z="0" /> <rotate angle="19.58" x="-0.7404" y="1" z="-0.8586" /> <scale x="0.1121" y="0.07893" z="0.09413" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="266.7" x="0" y="1" z="0" /> <translate x="15.41" y="0.07625" z="0" /> <rotate angle="87.2" x="-0.4139" y="1" z="-0.08109" /> <scale x="0.1414" y="0.1005" z="0.1006" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="56.71" x="0" y="1" z="0" /> <translate x="15.79" y="0.1257" z="0" /> <rotate angle="88" x="0.9313" y="1" z="-0.3809" /> <scale x="0.08134" y="0.06299" z="0.06549" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="128.4" x="0" y="1" z="0" /> <translate x="14.9" y="-0.2922" z="0" /> <rotate angle="95.1" x="-0.8205" y="1" z="-0.201" /> <scale x="0.06995" y="0.06836" z="0.05993" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15" x="0" y="1" z="0" /> <translate x="14.94" y="0.2689" z="0" /> <rotate angle="270.2" x="0.3151" y="1" z="0.432" /> <scale x="0.05658" y="0.05621" z="0.06856" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="316.5" x="0" y="1" z="0" /> <translate x="15.68" y="-0.4659" z="0" /> <rotate angle="300.7" x="0.7839" y="1" z="0.2547" /> <scale x="0.06064" y="0.04582" z="0.03882" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="264.2" x="0" y="1" z="0" /> <translate x="16.52" y="0.8986" z="0" /> <rotate angle="289.7" x="0.6528" y="1" z="0.1681" /> <scale x="0.05329" y="0.04212" z="0.0631" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="321.4" x="0" y="1" z="0" /> <translate x="16.27" y="-0.0882" z="0" /> <rotate angle="300.9" x="0.1171" y="1" z="0.2555" /> <scale x="0.03338" y="0.03186" z="0.03266" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="225.4" x="0" y="1" z="0" /> <translate x="16.26" y="-0.2371" z="0" /> <rotate angle="181.1" x="0.0704" y="1" z="0.3186" /> <scale x="0.05899" y="0.07724" z="0.09655" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="23.78" x="0" y="1" z="0" /> <translate x="16.37" y="-0.001897" z="0" /> <rotate angle="351.3" x="-0.0121" y="1" z="-0.2349" /> <scale x="0.07269" y="0.04359" z="0.0731" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172.4" x="0" y="1" z="0" /> <translate x="16.27" y="0.1377" z="0" /> <rotate angle="53.07" x="-0.4921" y="1" z="0.4864" /> <scale x="0.1167" y="0.09345" z="0.08139" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="109.6" x="0" y="1" z="0" /> <translate x="16.04" y="0.1234" z="0" /> <rotate angle="104.7" x="0.03307" y="1" z="-0.07067" /> <scale x="0.07081" y="0.05629" z="0.07096" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="167.9" x="0" y="1" z="0" /> <translate x="15.14" y="0.009691" z="0" /> <rotate angle="6.302" x="-0.08206" y="1" z="0.6398" /> <scale x="0.0987" y="0.1194" z="0.152" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="348.5" x="0" y="1" z="0" /> <translate x="15.8" y="-0.02809" z="0" /> <rotate angle="188.7" x="0.9055" y="1" z="-0.7348" /> <scale x="0.1034" y="0.1042" z="0.09821" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="295.3" x="0" y="1" z="0" /> <translate x="15.92" y="0.2386" z="0" /> <rotate angle="175" x="-0.9503" y="1" z="-0.9928" /> <scale x="0.1344" y="0.08298" z="0.1484" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177" x="0" y="1" z="0" /> <translate x="15.8" y="-0.06181" z="0" /> <rotate angle="270.3" x="0.6782" y="1" z="-0.7599" /> <scale x="0.06313" y="0.06642" z="0.04974" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="333.5" x="0" y="1" z="0" /> <translate x="16.33" y="0.1826" z="0" /> <rotate angle="359.6" x="0.1784" y="1" z="-0.2786" /> <scale x="0.1059" y="0.09072" z="0.1134" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="154.1" x="0" y="1" z="0" /> <translate x="15.45" y="0.1547" z="0" /> <rotate angle="95.66" x="0.02193" y="1" z="-0.6203" /> <scale x="0.1003" y="0.1122" z="0.09781" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.4" x="0" y="1" z="0" /> <translate x="16.81" y="0.04841" z="0" /> <rotate angle="338.7" x="0.09846" y="1" z="0.4391" /> <scale x="0.142" y="0.1019" z="0.1492" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.81" x="0" y="1" z="0" /> <translate x="16.36" y="-0.5574" z="0" /> <rotate angle="45.83" x="-0.05563" y="1" z="-0.3127" /> <scale x="0.08543" y="0.06072" z="0.1231" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.2" x="0" y="1" z="0" /> <translate x="16.38" y="0.1778" z="0" /> <rotate angle="200.6" x="-0.2113" y="1" z="-0.6653" /> <scale x="0.1095" y="0.1103" z="0.1126" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="58.2" x="0" y="1" z="0" /> <translate x="15.32" y="0.3408" z="0" /> <rotate angle="50.25" x="-0.6152" y="1" z="-0.8186" /> <scale x="0.07438" y="0.05972" z="0.05801" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="123.1" x="0" y="1" z="0" /> <translate x="15.08" y="-0.2286" z="0" /> <rotate angle="269.9" x="-0.1744" y="1" z="-0.1722" /> <scale x="0.0526" y="0.05093" z="0.07582" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="188.7" x="0" y="1" z="0" /> <translate x="15.65" y="-0.06593" z="0" /> <rotate angle="226.7" x="0.7257" y="1" z="-0.5681" /> <scale x="0.08321" y="0.04226" z="0.06511" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="97.57" x="0" y="1" z="0" /> <translate x="15.4" y="0.1065" z="0" /> <rotate angle="314.2" x="-0.9564" y="1" z="-0.9355" /> <scale x="0.07351" y="0.07458" z="0.09187" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="255.4" x="0" y="1" z="0" /> <translate x="16.69" y="-0.459" z="0" /> <rotate angle="308" x="0.9445" y="1" z="-0.5031" /> <scale x="0.03741" y="0.03884" z="0.04783" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="39.26" x="0" y="1" z="0" /> <translate x="15.21" y="0.07783" z="0" /> <rotate angle="233" x="0.5296" y="1" z="-0.08535" /> <scale x="0.09652" y="0.08498" z="0.09859" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="198.5" x="0" y="1" z="0" /> <translate x="14.98" y="0.05133" z="0" /> <rotate angle="90.65" x="0.2726" y="1" z="0.3972" /> <scale x="0.1335" y="0.0886" z="0.09538" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="40.37" x="0" y="1" z="0" /> <translate x="15.04" y="-0.2494" z="0" /> <rotate angle="216.4" x="-0.9791" y="1" z="-0.397" /> <scale x="0.09154" y="0.06586" z="0.07274" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="165.8" x="0" y="1" z="0" /> <translate x="16.82" y="-0.4466" z="0" /> <rotate angle="253.7" x="-0.3852" y="1" z="-0.9564" /> <scale x="0.0696" y="0.05785" z="0.1057" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.4" x="0" y="1" z="0" /> <translate x="16.25" y="-0.5726" z="0" /> <rotate angle="81.64" x="-0.9318" y="1" z="-0.3239" /> <scale x="0.06647" y="0.06745" z="0.09765" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="151.4" x="0" y="1" z="0" /> <translate x="16.26" y="0.2003" z="0" /> <rotate angle="112.2" x="0.64" y="1" z="-0.5384" /> <scale x="0.1068" y="0.07266" z="0.1366" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="79.72" x="0" y="1" z="0" /> <translate x="16.42" y="0.5921" z="0" /> <rotate angle="80.4" x="-0.1659" y="1" z="0.3306" /> <scale x="0.08459" y="0.05312" z="0.05406" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="341.6" x="0" y="1" z="0" /> <translate x="15.19" y="-0.1899" z="0" /> <rotate angle="141.6" x="0.7963" y="1" z="0.7672" /> <scale x="0.1002" y="0.07925" z="0.09398" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="263.8" x="0" y="1" z="0" /> <translate x="16.89" y="0.1503" z="0" /> <rotate angle="268.7" x="-0.9362" y="1" z="0.3289" /> <scale x="0.1112" y="0.0835" z="0.1562" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="136.3" x="0" y="1" z="0" /> <translate x="15.65" y="-0.1047" z="0" /> <rotate angle="44.53" x="0.9285" y="1" z="-0.5852" /> <scale x="0.03494" y="0.02981" z="0.05126" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="128.4" x="0" y="1" z="0" /> <translate x="16.54" y="0.1857" z="0" /> <rotate angle="134.2" x="0.839" y="1" z="-0.6139" /> <scale x="0.1094" y="0.07063" z="0.1122" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="131.1" x="0" y="1" z="0" /> <translate x="16.69" y="0.3535" z="0" /> <rotate angle="22.53" x="0.8402" y="1" z="-0.486" /> <scale x="0.1312" y="0.06968" z="0.08151" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="269" x="0" y="1" z="0" /> <translate x="16.7" y="0.06808" z="0" /> <rotate angle="94.38" x="0.4333" y="1" z="-0.367" /> <scale x="0.06088" y="0.06932" z="0.07547" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="99.23" x="0" y="1" z="0" /> <translate x="14.91" y="0.02769" z="0" /> <rotate angle="171.1" x="0.9136" y="1" z="0.9078" /> <scale x="0.1229" y="0.05918" z="0.08156" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.1" x="0" y="1" z="0" /> <translate x="15.4" y="-0.7794" z="0" /> <rotate angle="288.9" x="0.477" y="1" z="0.6455" /> <scale x="0.07839" y="0.07643" z="0.06372" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="278.2" x="0" y="1" z="0" /> <translate x="16.11" y="-0.1442" z="0" /> <rotate angle="271" x="-0.5054" y="1" z="-0.8705" /> <scale x="0.08486" y="0.04583" z="0.05939" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.19" x="0" y="1" z="0" /> <translate x="16" y="0.2712" z="0" /> <rotate angle="95.36" x="-0.8318" y="1" z="-0.8072" /> <scale x="0.08929" y="0.06609" z="0.08961" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.5" x="0" y="1" z="0" /> <translate x="16.32" y="-0.2416" z="0" /> <rotate angle="304.9" x="0.3289" y="1" z="-0.7577" /> <scale x="0.08311" y="0.06741" z="0.08905" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="302.7" x="0" y="1" z="0" /> <translate x="15.49" y="0.08364" z="0" /> <rotate angle="89.07" x="-0.5093" y="1" z="-0.6934" /> <scale x="0.08408" y="0.08148" z="0.07459" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="318.3" x="0" y="1" z="0" /> <translate x="16.06" y="-0.1622" z="0" /> <rotate angle="235.2" x="0.9819" y="1" z="-0.7953" /> <scale x="0.1299" y="0.08956" z="0.1533" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.9" x="0" y="1" z="0" /> <translate x="16.54" y="0.3118" z="0" /> <rotate angle="42.92" x="-0.6209" y="1" z="0.9459" /> <scale x="0.1444" y="0.07126" z="0.1013" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209.9" x="0" y="1" z="0" /> <translate x="16.76" y="-0.4876" z="0" /> <rotate angle="38.08" x="0.1923" y="1" z="0.2399" /> <scale x="0.06884" y="0.07327" z="0.1019" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.35" x="0" y="1" z="0" /> <translate x="15.64" y="0.5049" z="0" /> <rotate angle="234.6" x="-0.5931" y="1" z="-0.9772" /> <scale x="0.04336" y="0.03701" z="0.05587" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="117.8" x="0" y="1" z="0" /> <translate x="16.26" y="0.12" z="0" /> <rotate angle="36.5" x="-0.2094" y="1" z="0.1003" /> <scale x="0.06864" y="0.04777" z="0.04303" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.1" x="0" y="1" z="0" /> <translate x="15.08" y="0.278" z="0" /> <rotate angle="110.7" x="0.9064" y="1" z="-0.3753" /> <scale x="0.06115" y="0.04181" z="0.04762" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="203.9" x="0" y="1" z="0" /> <translate x="15.61" y="-0.6053" z="0" /> <rotate angle="73.32" x="-0.9882" y="1" z="0.8033" /> <scale x="0.1191" y="0.08805" z="0.1474" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="152.6" x="0" y="1" z="0" /> <translate x="16.54" y="0.3506" z="0" /> <rotate angle="5.34" x="0.1031" y="1" z="0.2813" /> <scale x="0.09415" y="0.06005" z="0.06106" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="327.5" x="0" y="1" z="0" /> <translate x="15.08" y="-0.2424" z="0" /> <rotate angle="333.2" x="-0.7824" y="1" z="-0.01898" /> <scale x="0.06726" y="0.06092" z="0.08649" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="289.7" x="0" y="1" z="0" /> <translate x="16.83" y="-0.234" z="0" /> <rotate angle="173.8" x="-0.8933" y="1" z="0.8523" /> <scale x="0.04482" y="0.05645" z="0.07424" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.6" x="0" y="1" z="0" /> <translate x="16.71" y="-0.4751" z="0" /> <rotate angle="304.7" x="0.6584" y="1" z="-0.6341" /> <scale x="0.06376" y="0.03749" z="0.05131" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.53" x="0" y="1" z="0" /> <translate x="15.7" y="-0.448" z="0" /> <rotate angle="261" x="0.7946" y="1" z="-0.9178" /> <scale x="0.08056" y="0.05623" z="0.07347" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.4" x="0" y="1" z="0" /> <translate x="16.41" y="0.6489" z="0" /> <rotate angle="110.2" x="-0.1599" y="1" z="0.1652" /> <scale x="0.05362" y="0.04149" z="0.05445" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="153.3" x="0" y="1" z="0" /> <translate x="16.22" y="0.1585" z="0" /> <rotate angle="176.2" x="-0.5295" y="1" z="0.5271" /> <scale x="0.07724" y="0.04888" z="0.08593" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.8" x="0" y="1" z="0" /> <translate x="15.82" y="0.1697" z="0" /> <rotate angle="159.1" x="0.02032" y="1" z="-0.9185" /> <scale x="0.03857" y="0.03833" z="0.03748" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="229.1" x="0" y="1" z="0" /> <translate x="15.06" y="0.3581" z="0" /> <rotate angle="181.4" x="-0.2443" y="1" z="0.9017" /> <scale x="0.1237" y="0.0853" z="0.07766" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.03" x="0" y="1" z="0" /> <translate x="16.61" y="0.5679" z="0" /> <rotate angle="344.4" x="0.8321" y="1" z="-0.6698" /> <scale x="0.09252" y="0.1125" z="0.1128" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="283.8" x="0" y="1" z="0" /> <translate x="16.76" y="-0.01383" z="0" /> <rotate angle="322.8" x="-0.45" y="1" z="0.6313" /> <scale x="0.04179" y="0.04142" z="0.0365" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.69" x="0" y="1" z="0" /> <translate x="15.9" y="0.2096" z="0" /> <rotate angle="65.55" x="-0.6775" y="1" z="0.8728" /> <scale x="0.06389" y="0.04632" z="0.04597" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.7" x="0" y="1" z="0" /> <translate x="16.69" y="-0.1154" z="0" /> <rotate angle="229.1" x="-0.2804" y="1" z="0.7459" /> <scale x="0.06462" y="0.03565" z="0.0562" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.9" x="0" y="1" z="0" /> <translate x="16.06" y="0.1217" z="0" /> <rotate angle="95.31" x="0.981" y="1" z="0.1547" /> <scale x="0.1394" y="0.09802" z="0.1525" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="129.7" x="0" y="1" z="0" /> <translate x="16.43" y="-0.1107" z="0" /> <rotate angle="295.1" x="-0.4927" y="1" z="0.2785" /> <scale x="0.06433" y="0.07162" z="0.05818" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="354.3" x="0" y="1" z="0" /> <translate x="16.07" y="-0.1564" z="0" /> <rotate angle="155.6" x="0.02536" y="1" z="0.7911" /> <scale x="0.02893" y="0.0265" z="0.04296" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="47.53" x="0" y="1" z="0" /> <translate x="15.35" y="-0.2596" z="0" /> <rotate angle="38.29" x="-0.2857" y="1" z="-0.5515" /> <scale x="0.07047" y="0.05937" z="0.09018" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="210.1" x="0" y="1" z="0" /> <translate x="16.08" y="0.139" z="0" /> <rotate angle="53.75" x="-0.8084" y="1" z="0.2764" /> <scale x="0.06461" y="0.08064" z="0.07001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="313.7" x="0" y="1" z="0" /> <translate x="16.46" y="0.4694" z="0" /> <rotate angle="202.4" x="-0.2993" y="1" z="0.2912" /> <scale x="0.0654" y="0.04606" z="0.0828" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="159.8" x="0" y="1" z="0" /> <translate x="16.77" y="-0.02734" z="0" /> <rotate angle="85.56" x="-0.8832" y="1" z="0.5577" /> <scale x="0.08812" y="0.09858" z="0.1145" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.446" x="0" y="1" z="0" /> <translate x="16" y="-0.2631" z="0" /> <rotate angle="182.5" x="0.2831" y="1" z="0.6268" /> <scale x="0.09792" y="0.08476" z="0.1328" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="62.87" x="0" y="1" z="0" /> <translate x="15.52" y="-0.03428" z="0" /> <rotate angle="304" x="0.4904" y="1" z="-0.06947" /> <scale x="0.1404" y="0.1064" z="0.08449" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="267" x="0" y="1" z="0" /> <translate x="15.8" y="0.1049" z="0" /> <rotate angle="120.8" x="0.4993" y="1" z="0.3902" /> <scale x="0.04605" y="0.04181" z="0.04364" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="304.3" x="0" y="1" z="0" /> <translate x="16.32" y="-0.04459" z="0" /> <rotate angle="231.1" x="0.9303" y="1" z="-0.566" /> <scale x="0.09296" y="0.06413" z="0.06809" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="316.8" x="0" y="1" z="0" /> <translate x="14.93" y="0.4424" z="0" /> <rotate angle="268.6" x="-0.3463" y="1" z="0.7603" /> <scale x="0.05339" y="0.05693" z="0.08036" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.3" x="0" y="1" z="0" /> <translate x="15.38" y="0.413" z="0" /> <rotate angle="302.3" x="0.3952" y="1" z="0.715" /> <scale x="0.1125" y="0.1015" z="0.1005" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="157.4" x="0" y="1" z="0" /> <translate x="16.35" y="-0.271" z="0" /> <rotate angle="28.01" x="0.8216" y="1" z="-0.7108" /> <scale x="0.0808" y="0.06254" z="0.09805" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="9.685" x="0" y="1" z="0" /> <translate x="15.11" y="0.2903" z="0" /> <rotate angle="228.2" x="0.394" y="1" z="0.4736" /> <scale x="0.03785" y="0.03254" z="0.05886" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="23.68" x="0" y="1" z="0" /> <translate x="16.08" y="-0.139" z="0" /> <rotate angle="23.74" x="0.7356" y="1" z="0.8288" /> <scale x="0.08656" y="0.06746" z="0.08978" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="340" x="0" y="1" z="0" /> <translate x="15.11" y="0.04684" z="0" /> <rotate angle="297" x="0.2631" y="1" z="-0.4253" /> <scale x="0.05209" y="0.03986" z="0.04657" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="35.96" x="0" y="1" z="0" /> <translate x="15.1" y="0.164" z="0" /> <rotate angle="7.531" x="-0.4866" y="1" z="-0.4348" /> <scale x="0.08902" y="0.07871" z="0.1032" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="257.7" x="0" y="1" z="0" /> <translate x="15.64" y="-0.3885" z="0" /> <rotate angle="148.7" x="-0.1271" y="1" z="0.5461" /> <scale x="0.1033" y="0.07231" z="0.06132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="124.8" x="0" y="1" z="0" /> <translate x="16.31" y="0.8146" z="0" /> <rotate angle="295.1" x="-0.6593" y="1" z="-0.9974" /> <scale x="0.07337" y="0.08354" z="0.06671" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.73" x="0" y="1" z="0" /> <translate x="16.42" y="0.03241" z="0" /> <rotate angle="178" x="-0.3056" y="1" z="0.6637" /> <scale x="0.08374" y="0.07733" z="0.06824" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="93.81" x="0" y="1" z="0" /> <translate x="16.79" y="-0.004537" z="0" /> <rotate angle="39.57" x="0.2731" y="1" z="-0.8382" /> <scale x="0.05432" y="0.05766" z="0.06547" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="283.6" x="0" y="1" z="0" /> <translate x="16.29" y="0.1132" z="0" /> <rotate angle="31.02" x="0.7769" y="1" z="-0.9497" /> <scale x="0.06774" y="0.05457" z="0.08887" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="74.2" x="0" y="1" z="0" /> <translate x="15.43" y="-0.479" z="0" /> <rotate angle="84.09" x="-0.07818" y="1" z="0.06309" /> <scale x="0.1212" y="0.09104" z="0.149" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271.6" x="0" y="1" z="0" /> <translate x="16.41" y="-0.1965" z="0" /> <rotate angle="267.1" x="-0.6609" y="1" z="-0.1224" /> <scale x="0.05505" y="0.06504" z="0.07615" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="278.4" x="0" y="1" z="0" /> <translate x="16.06" y="-0.2576" z="0" /> <rotate angle="68.97" x="-0.397" y="1" z="0.4063" /> <scale x="0.05018" y="0.04899" z="0.04327" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.7" x="0" y="1" z="0" /> <translate x="15.21" y="0.147" z="0" /> <rotate angle="68.14" x="0.9503" y="1" z="0.4575" /> <scale x="0.07031" y="0.0461" z="0.06223" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36.65" x="0" y="1" z="0" /> <translate x="16.82" y="0.2193" z="0" /> <rotate angle="264" x="-0.1302" y="1" z="-0.6076" /> <scale x="0.04573" y="0.04883" z="0.05784" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="229.7" x="0" y="1" z="0" /> <translate x="15.11" y="0.09379" z="0" /> <rotate angle="180.2" x="0.2648" y="1" z="-0.07344" /> <scale x="0.04045" y="0.03945" z="0.04805" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.05" x="0" y="1" z="0" /> <translate x="16.11" y="0.3341" z="0" /> <rotate angle="206.6" x="0.4982" y="1" z="-0.1577" /> <scale x="0.08747" y="0.07361" z="0.07322" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.28" x="0" y="1" z="0" /> <translate x="16.34" y="0.4403" z="0" /> <rotate angle="163.4" x="-0.374" y="1" z="0.2566" /> <scale x="0.1248" y="0.08981" z="0.1118" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="35.23" x="0" y="1" z="0" /> <translate x="15.74" y="-0.413" z="0" /> <rotate angle="152.5" x="-0.08961" y="1" z="0.2431" /> <scale x="0.1245" y="0.09406" z="0.09386" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="147.4" x="0" y="1" z="0" /> <translate x="16.25" y="0.2015" z="0" /> <rotate angle="350.9" x="-0.9237" y="1" z="0.08672" /> <scale x="0.1154" y="0.07472" z="0.0983" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="57.9" x="0" y="1" z="0" /> <translate x="16.46" y="-0.09452" z="0" /> <rotate angle="194.8" x="0.4346" y="1" z="0.02438" /> <scale x="0.1261" y="0.07983" z="0.1302" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.1" x="0" y="1" z="0" /> <translate x="16.56" y="-0.3564" z="0" /> <rotate angle="274.6" x="-0.7552" y="1" z="0.9689" /> <scale x="0.1035" y="0.1095" z="0.1172" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="128" x="0" y="1" z="0" /> <translate x="15.01" y="-0.04887" z="0" /> <rotate angle="151.4" x="0.3965" y="1" z="-0.2957" /> <scale x="0.0608" y="0.03916" z="0.06153" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.46" x="0" y="1" z="0" /> <translate x="15.35" y="-0.04446" z="0" /> <rotate angle="76.32" x="-0.7414" y="1" z="0.5532" /> <scale x="0.07269" y="0.08049" z="0.08177" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="291.4" x="0" y="1" z="0" /> <translate x="16.17" y="-0.8289" z="0" /> <rotate angle="127.1" x="0.2776" y="1" z="0.6375" /> <scale x="0.08529" y="0.05677" z="0.1051" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="293.8" x="0" y="1" z="0" /> <translate x="15.84" y="-0.1214" z="0" /> <rotate angle="96.27" x="-0.2477" y="1" z="-0.4929" /> <scale x="0.06153" y="0.03803" z="0.06205" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="153.4" x="0" y="1" z="0" /> <translate x="15.27" y="0.4242" z="0" /> <rotate angle="108.7" x="-0.0409" y="1" z="-0.143" /> <scale x="0.0456" y="0.02867" z="0.03408" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="229.4" x="0" y="1" z="0" /> <translate x="16.22" y="-0.5222" z="0" /> <rotate angle="282.3" x="-0.7192" y="1" z="0.6627" /> <scale x="0.08583" y="0.1089" z="0.1454" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="227.9" x="0" y="1" z="0" /> <translate x="14.93" y="0.6119" z="0" /> <rotate angle="36.54" x="-0.7145" y="1" z="-0.5327" /> <scale x="0.05216" y="0.03539" z="0.03488" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.5" x="0" y="1" z="0" /> <translate x="15.59" y="0.4351" z="0" /> <rotate angle="281.3" x="0.3369" y="1" z="0.7878" /> <scale x="0.08908" y="0.1064" z="0.1185" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="283.7" x="0" y="1" z="0" /> <translate x="16.58" y="0.6205" z="0" /> <rotate angle="157.9" x="0.7654" y="1" z="0.1101" /> <scale x="0.06445" y="0.04692" z="0.06615" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.22" x="0" y="1" z="0" /> <translate x="15.37" y="0.2614" z="0" /> <rotate angle="179.3" x="0.07909" y="1" z="0.7258" /> <scale x="0.04437" y="0.02977" z="0.04503" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="2.378" x="0" y="1" z="0" /> <translate x="16.58" y="0.3133" z="0" /> <rotate angle="135" x="-0.1624" y="1" z="0.9212" /> <scale x="0.0852" y="0.07112" z="0.0989" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="27.14" x="0" y="1" z="0" /> <translate x="16.17" y="-0.05524" z="0" /> <rotate angle="353.4" x="0.02125" y="1" z="-0.03065" /> <scale x="0.1053" y="0.09227" z="0.08522" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="323.1" x="0" y="1" z="0" /> <translate x="14.97" y="-0.06356" z="0" /> <rotate angle="131.8" x="-0.05093" y="1" z="0.05108" /> <scale x="0.1125" y="0.07695" z="0.1273" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277.4" x="0" y="1" z="0" /> <translate x="15.32" y="-0.3367" z="0" /> <rotate angle="145.3" x="0.007498" y="1" z="-0.4566" /> <scale x="0.1075" y="0.06445" z="0.1075" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.3" x="0" y="1" z="0" /> <translate x="16.85" y="0.1452" z="0" /> <rotate angle="107.7" x="0.1729" y="1" z="0.2696" /> <scale x="0.1162" y="0.07244" z="0.08806" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="282.3" x="0" y="1" z="0" /> <translate x="14.98" y="-0.1245" z="0" /> <rotate angle="68.38" x="0.8429" y="1" z="0.2174" /> <scale x="0.06502" y="0.06416" z="0.06269" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="236.9" x="0" y="1" z="0" /> <translate x="16.48" y="-0.7181" z="0" /> <rotate angle="250.7" x="0.1926" y="1" z="0.362" /> <scale x="0.1301" y="0.1032" z="0.1312" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="76.5" x="0" y="1" z="0" /> <translate x="16.23" y="-0.573" z="0" /> <rotate angle="329.1" x="0.3114" y="1" z="-0.2623" /> <scale x="0.03973" y="0.0302" z="0.05721" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="296.1" x="0" y="1" z="0" /> <translate x="16.47" y="0.1553" z="0" /> <rotate angle="114.7" x="-0.1386" y="1" z="0.2835" /> <scale x="0.07744" y="0.0653" z="0.08634" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="336.2" x="0" y="1" z="0" /> <translate x="15.01" y="-0.09042" z="0" /> <rotate angle="160.7" x="-0.9717" y="1" z="-0.2257" /> <scale x="0.06014" y="0.04208" z="0.06343" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="213.1" x="0" y="1" z="0" /> <translate x="16.77" y="-0.04083" z="0" /> <rotate angle="232" x="-0.5754" y="1" z="-0.6965" /> <scale x="0.1264" y="0.09812" z="0.09764" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="5.591" x="0" y="1" z="0" /> <translate x="14.91" y="-0.07208" z="0" /> <rotate angle="6.4" x="0.4387" y="1" z="-0.5155" /> <scale x="0.09559" y="0.1203" z="0.09871" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="264.1" x="0" y="1" z="0" /> <translate x="15.27" y="-0.1631" z="0" /> <rotate angle="262.7" x="-0.8314" y="1" z="0.2572" /> <scale x="0.05183" y="0.03941" z="0.05401" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="255.3" x="0" y="1" z="0" /> <translate x="15.82" y="0.2441" z="0" /> <rotate angle="234.3" x="0.6347" y="1" z="-0.8406" /> <scale x="0.1433" y="0.07665" z="0.08987" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="112" x="0" y="1" z="0" /> <translate x="16.36" y="-0.1105" z="0" /> <rotate angle="132.3" x="0.1499" y="1" z="-0.1226" /> <scale x="0.06684" y="0.04365" z="0.04043" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="243.7" x="0" y="1" z="0" /> <translate x="15.19" y="0.09751" z="0" /> <rotate angle="283" x="0.8898" y="1" z="0.5692" /> <scale x="0.1057" y="0.07521" z="0.09132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="204.1" x="0" y="1" z="0" /> <translate x="15.48" y="-0.3179" z="0" /> <rotate angle="119.5" x="0.2116" y="1" z="0.9549" /> <scale x="0.05838" y="0.04006" z="0.05439" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="299.3" x="0" y="1" z="0" /> <translate x="16.1" y="-0.1333" z="0" /> <rotate angle="322.6" x="0.615" y="1" z="-0.4334" /> <scale x="0.1111" y="0.1048" z="0.1273" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.6066" x="0" y="1" z="0" /> <translate x="15.43" y="0.3455" z="0" /> <rotate angle="15.23" x="0.6665" y="1" z="0.6235" /> <scale x="0.08208" y="0.07228" z="0.09616" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="312.2" x="0" y="1" z="0" /> <translate x="16.04" y="-0.102" z="0" /> <rotate angle="30.62" x="0.1073" y="1" z="0.5948" /> <scale x="0.1251" y="0.1087" z="0.1023" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.15" x="0" y="1" z="0" /> <translate x="16.4" y="0.6755" z="0" /> <rotate angle="167.5" x="-0.5868" y="1" z="-0.4905" /> <scale x="0.1041" y="0.1044" z="0.1371" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="270.4" x="0" y="1" z="0" /> <translate x="16.48" y="-0.1452" z="0" /> <rotate angle="322.9" x="0.7702" y="1" z="0.04372" /> <scale x="0.131" y="0.07804" z="0.118" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="171.6" x="0" y="1" z="0" /> <translate x="16.08" y="0.03755" z="0" /> <rotate angle="130.6" x="0.1289" y="1" z="-0.195" /> <scale x="0.0465" y="0.03834" z="0.0639" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="186.2" x="0" y="1" z="0" /> <translate x="15.2" y="1.151" z="0" /> <rotate angle="56.22" x="0.1944" y="1" z="-0.3102" /> <scale x="0.05625" y="0.06284" z="0.08636" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="187" x="0" y="1" z="0" /> <translate x="14.94" y="0.3313" z="0" /> <rotate angle="204.2" x="-0.4768" y="1" z="0.5584" /> <scale x="0.05568" y="0.04072" z="0.04267" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="153.3" x="0" y="1" z="0" /> <translate x="16.79" y="0.06998" z="0" /> <rotate angle="65.06" x="-0.8327" y="1" z="-0.898" /> <scale x="0.108" y="0.07795" z="0.104" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="200.7" x="0" y="1" z="0" /> <translate x="16.64" y="-0.6432" z="0" /> <rotate angle="215.3" x="-0.2052" y="1" z="-0.7602" /> <scale x="0.103" y="0.07832" z="0.06" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="345.3" x="0" y="1" z="0" /> <translate x="15.41" y="-0.4602" z="0" /> <rotate angle="57.5" x="0.9315" y="1" z="0.9834" /> <scale x="0.1389" y="0.09547" z="0.1222" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="79.82" x="0" y="1" z="0" /> <translate x="14.98" y="-0.1974" z="0" /> <rotate angle="301.4" x="-0.9059" y="1" z="0.5727" /> <scale x="0.05743" y="0.06058" z="0.07833" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="255.5" x="0" y="1" z="0" /> <translate x="16.19" y="0.1181" z="0" /> <rotate angle="107.6" x="0.1829" y="1" z="0.5158" /> <scale x="0.06114" y="0.05175" z="0.05866" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="37.95" x="0" y="1" z="0" /> <translate x="15.55" y="-0.01084" z="0" /> <rotate angle="85.84" x="-0.7137" y="1" z="0.3553" /> <scale x="0.04889" y="0.05003" z="0.05058" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.541" x="0" y="1" z="0" /> <translate x="16.33" y="0.03205" z="0" /> <rotate angle="319.9" x="-0.7205" y="1" z="-0.1055" /> <scale x="0.1028" y="0.1202" z="0.1507" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="34.92" x="0" y="1" z="0" /> <translate x="16.76" y="0.08921" z="0" /> <rotate angle="296.3" x="-0.04492" y="1" z="0.2564" /> <scale x="0.1247" y="0.09043" z="0.1047" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.4" x="0" y="1" z="0" /> <translate x="15.34" y="0.5188" z="0" /> <rotate angle="148.2" x="-0.6886" y="1" z="-0.4578" /> <scale x="0.07066" y="0.08516" z="0.07722" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="302.2" x="0" y="1" z="0" /> <translate x="15.57" y="0.1932" z="0" /> <rotate angle="41.1" x="0.9572" y="1" z="-0.8863" /> <scale x="0.0548" y="0.04007" z="0.06843" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="322.2" x="0" y="1" z="0" /> <translate x="16.24" y="0.09636" z="0" /> <rotate angle="356.8" x="0.9962" y="1" z="0.8502" /> <scale x="0.0562" y="0.04476" z="0.06041" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="35.12" x="0" y="1" z="0" /> <translate x="15.48" y="0.387" z="0" /> <rotate angle="352.3" x="-0.9679" y="1" z="0.614" /> <scale x="0.08862" y="0.1075" z="0.1057" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="122.7" x="0" y="1" z="0" /> <translate x="15.18" y="0.6613" z="0" /> <rotate angle="78.58" x="0.1427" y="1" z="-0.7239" /> <scale x="0.07092" y="0.06765" z="0.109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="64.85" x="0" y="1" z="0" /> <translate x="16.44" y="0.007991" z="0" /> <rotate angle="219.1" x="-0.009039" y="1" z="-0.4522" /> <scale x="0.08511" y="0.06573" z="0.07829" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="74.17" x="0" y="1" z="0" /> <translate x="16.12" y="-0.1677" z="0" /> <rotate angle="146.9" x="0.4433" y="1" z="-0.8893" /> <scale x="0.07595" y="0.05791" z="0.1054" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="291.8" x="0" y="1" z="0" /> <translate x="15.57" y="-0.6171" z="0" /> <rotate angle="327.7" x="-0.04677" y="1" z="0.744" /> <scale x="0.1411" y="0.09229" z="0.08211" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.85" x="0" y="1" z="0" /> <translate x="15.27" y="0.1643" z="0" /> <rotate angle="187.1" x="-0.1085" y="1" z="0.03125" /> <scale x="0.05048" y="0.04585" z="0.03845" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.48" x="0" y="1" z="0" /> <translate x="16.33" y="-0.2917" z="0" /> <rotate angle="137.3" x="0.5026" y="1" z="-0.8776" /> <scale x="0.1384" y="0.08266" z="0.1279" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="314.2" x="0" y="1" z="0" /> <translate x="16.81" y="-0.4198" z="0" /> <rotate angle="80.53" x="-0.6352" y="1" z="-0.7946" /> <scale x="0.08971" y="0.05337" z="0.1124" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="90.16" x="0" y="1" z="0" /> <translate x="16.53" y="0.01371" z="0" /> <rotate angle="6.367" x="0.1988" y="1" z="0.153" /> <scale x="0.03237" y="0.03756" z="0.03489" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="188.2" x="0" y="1" z="0" /> <translate x="16.3" y="0.5639" z="0" /> <rotate angle="180.3" x="-0.4408" y="1" z="-0.7559" /> <scale x="0.07601" y="0.06787" z="0.1041" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146" x="0" y="1" z="0" /> <translate x="15.17" y="0.4254" z="0" /> <rotate angle="268.8" x="-0.6714" y="1" z="0.652" /> <scale x="0.1135" y="0.06145" z="0.09734" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="337.5" x="0" y="1" z="0" /> <translate x="15.68" y="-0.5879" z="0" /> <rotate angle="121.9" x="-0.5192" y="1" z="-0.3298" /> <scale x="0.08184" y="0.08526" z="0.1018" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="156.8" x="0" y="1" z="0" /> <translate x="16.86" y="0.3209" z="0" /> <rotate angle="19.28" x="0.03475" y="1" z="0.9157" /> <scale x="0.1402" y="0.1041" z="0.1358" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="336.4" x="0" y="1" z="0" /> <translate x="15.4" y="-0.4372" z="0" /> <rotate angle="181.7" x="-0.9583" y="1" z="-0.7212" /> <scale x="0.07414" y="0.0457" z="0.06987" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349.1" x="0" y="1" z="0" /> <translate x="16.45" y="0.2328" z="0" /> <rotate angle="318.5" x="-0.9313" y="1" z="0.2831" /> <scale x="0.1343" y="0.1148" z="0.153" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.68" x="0" y="1" z="0" /> <translate x="16.26" y="-0.06419" z="0" /> <rotate angle="156.1" x="0.9017" y="1" z="-0.425" /> <scale x="0.1322" y="0.08626" z="0.1247" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="109.9" x="0" y="1" z="0" /> <translate x="16.19" y="0.4328" z="0" /> <rotate angle="96.63" x="-0.06717" y="1" z="0.06766" /> <scale x="0.05371" y="0.04994" z="0.05125" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="53.43" x="0" y="1" z="0" /> <translate x="15.15" y="0.1979" z="0" /> <rotate angle="196.7" x="0.6795" y="1" z="0.2199" /> <scale x="0.06686" y="0.05341" z="0.05765" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.3" x="0" y="1" z="0" /> <translate x="16.2" y="0.2144" z="0" /> <rotate angle="220.6" x="-0.06207" y="1" z="-0.379" /> <scale x="0.06544" y="0.04558" z="0.05978" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.21" x="0" y="1" z="0" /> <translate x="15.34" y="-0.343" z="0" /> <rotate angle="85.87" x="0.1133" y="1" z="-0.01719" /> <scale x="0.06556" y="0.0687" z="0.1128" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="102.5" x="0" y="1" z="0" /> <translate x="16.87" y="-0.02689" z="0" /> <rotate angle="313.7" x="-0.12" y="1" z="-0.876" /> <scale x="0.07747" y="0.04418" z="0.04929" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.6" x="0" y="1" z="0" /> <translate x="15.78" y="-0.01541" z="0" /> <rotate angle="121.3" x="-0.2951" y="1" z="0.3507" /> <scale x="0.07687" y="0.05396" z="0.04777" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="221.9" x="0" y="1" z="0" /> <translate x="16.6" y="-0.1676" z="0" /> <rotate angle="273.5" x="-0.04952" y="1" z="0.5699" /> <scale x="0.1151" y="0.102" z="0.1305" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="255.1" x="0" y="1" z="0" /> <translate x="16.73" y="0.4935" z="0" /> <rotate angle="346.6" x="0.1439" y="1" z="-0.1642" /> <scale x="0.04683" y="0.0337" z="0.04034" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="282.1" x="0" y="1" z="0" /> <translate x="16.65" y="0.5078" z="0" /> <rotate angle="260.3" x="-0.4142" y="1" z="-0.2186" /> <scale x="0.08782" y="0.07392" z="0.09227" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.9" x="0" y="1" z="0" /> <translate x="15.67" y="-0.2691" z="0" /> <rotate angle="109.5" x="-0.71" y="1" z="0.1509" /> <scale x="0.1164" y="0.09056" z="0.09439" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209.4" x="0" y="1" z="0" /> <translate x="15.08" y="0.5537" z="0" /> <rotate angle="345.2" x="-0.5914" y="1" z="-0.1471" /> <scale x="0.1098" y="0.1151" z="0.1477" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="327.8" x="0" y="1" z="0" /> <translate x="14.92" y="0.4316" z="0" /> <rotate angle="359.4" x="0.0349" y="1" z="0.03453" /> <scale x="0.1061" y="0.07708" z="0.08672" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.7" x="0" y="1" z="0" /> <translate x="15.68" y="0.1326" z="0" /> <rotate angle="243.5" x="0.0505" y="1" z="-0.8021" /> <scale x="0.0763" y="0.05346" z="0.0916" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.8" x="0" y="1" z="0" /> <translate x="15.7" y="-0.4237" z="0" /> <rotate angle="224.9" x="0.9922" y="1" z="-0.3134" /> <scale x="0.1524" y="0.09471" z="0.1149" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="190.8" x="0" y="1" z="0" /> <translate x="16.53" y="-0.1719" z="0" /> <rotate angle="184.5" x="-0.779" y="1" z="0.789" /> <scale x="0.04932" y="0.05489" z="0.0662" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.4" x="0" y="1" z="0" /> <translate x="16.54" y="0.7312" z="0" /> <rotate angle="181.8" x="-0.6238" y="1" z="-0.6352" /> <scale x="0.06182" y="0.05576" z="0.07842" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="226.8" x="0" y="1" z="0" /> <translate x="16.11" y="-0.04486" z="0" /> <rotate angle="148.1" x="0.5753" y="1" z="-0.3865" /> <scale x="0.09305" y="0.06135" z="0.05207" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.7" x="0" y="1" z="0" /> <translate x="14.91" y="-0.2257" z="0" /> <rotate angle="199.2" x="-0.468" y="1" z="0.2936" /> <scale x="0.1021" y="0.06295" z="0.09264" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.3" x="0" y="1" z="0" /> <translate x="16.89" y="0.6336" z="0" /> <rotate angle="273.4" x="-0.7867" y="1" z="-0.7998" /> <scale x="0.08681" y="0.05948" z="0.07282" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="61.39" x="0" y="1" z="0" /> <translate x="15.94" y="0.2139" z="0" /> <rotate angle="116.2" x="0.4309" y="1" z="-0.2923" /> <scale x="0.08301" y="0.06812" z="0.1309" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="60.99" x="0" y="1" z="0" /> <translate x="15.43" y="-0.4322" z="0" /> <rotate angle="161.9" x="-0.2287" y="1" z="-0.8906" /> <scale x="0.06081" y="0.04077" z="0.04451" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="320.6" x="0" y="1" z="0" /> <translate x="16.06" y="0.3646" z="0" /> <rotate angle="307.7" x="-0.3704" y="1" z="0.7977" /> <scale x="0.08141" y="0.05918" z="0.1206" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="293.7" x="0" y="1" z="0" /> <translate x="15.51" y="-0.09457" z="0" /> <rotate angle="87.45" x="-0.2204" y="1" z="0.4369" /> <scale x="0.1202" y="0.07522" z="0.1197" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="79.7" x="0" y="1" z="0" /> <translate x="15.52" y="0.2854" z="0" /> <rotate angle="67.16" x="0.9431" y="1" z="-0.4186" /> <scale x="0.0942" y="0.07453" z="0.1019" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.2" x="0" y="1" z="0" /> <translate x="15.13" y="-0.2843" z="0" /> <rotate angle="44.38" x="0.6517" y="1" z="-0.2975" /> <scale x="0.08199" y="0.06702" z="0.06508" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="88.18" x="0" y="1" z="0" /> <translate x="15.28" y="-0.05395" z="0" /> <rotate angle="254.1" x="-0.8147" y="1" z="-0.4607" /> <scale x="0.04739" y="0.03178" z="0.03424" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.6" x="0" y="1" z="0" /> <translate x="15.16" y="0.2518" z="0" /> <rotate angle="127.1" x="0.4449" y="1" z="-0.2462" /> <scale x="0.09602" y="0.07366" z="0.06356" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="345" x="0" y="1" z="0" /> <translate x="15.32" y="0.3954" z="0" /> <rotate angle="93.87" x="0.7992" y="1" z="0.1751" /> <scale x="0.05874" y="0.03944" z="0.06794" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="132.5" x="0" y="1" z="0" /> <translate x="15.39" y="-0.1259" z="0" /> <rotate angle="184.7" x="0.08519" y="1" z="-0.4592" /> <scale x="0.0784" y="0.0899" z="0.0733" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277.8" x="0" y="1" z="0" /> <translate x="15.67" y="-0.2488" z="0" /> <rotate angle="306.4" x="-0.3579" y="1" z="0.3255" /> <scale x="0.06348" y="0.04312" z="0.0548" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="39.23" x="0" y="1" z="0" /> <translate x="16.02" y="-0.3789" z="0" /> <rotate angle="112.1" x="-0.5472" y="1" z="-0.7477" /> <scale x="0.07255" y="0.05214" z="0.05364" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="258" x="0" y="1" z="0" /> <translate x="15.46" y="-0.6293" z="0" /> <rotate angle="99.55" x="-0.9409" y="1" z="0.3592" /> <scale x="0.135" y="0.1037" z="0.08553" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238.9" x="0" y="1" z="0" /> <translate x="15.6" y="0.4371" z="0" /> <rotate angle="304.8" x="-0.2958" y="1" z="0.2577" /> <scale x="0.08449" y="0.06785" z="0.06549" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="65.4" x="0" y="1" z="0" /> <translate x="15.13" y="0.486" z="0" /> <rotate angle="71.31" x="-0.3938" y="1" z="-0.2385" /> <scale x="0.07542" y="0.06415" z="0.08302" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="14.12" x="0" y="1" z="0" /> <translate x="15.52" y="-0.2971" z="0" /> <rotate angle="258" x="-0.4906" y="1" z="-0.1301" /> <scale x="0.07872" y="0.09119" z="0.1016" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.4" x="0" y="1" z="0" /> <translate x="15.6" y="0.6636" z="0" /> <rotate angle="218.7" x="-0.9053" y="1" z="-0.5111" /> <scale x="0.0958" y="0.06782" z="0.1332" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="40.03" x="0" y="1" z="0" /> <translate x="16.48" y="0.004052" z="0" /> <rotate angle="250.1" x="-0.2127" y="1" z="0.4951" /> <scale x="0.07356" y="0.05301" z="0.04428" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="298.3" x="0" y="1" z="0" /> <translate x="15.46" y="0.715" z="0" /> <rotate angle="298.8" x="0.2562" y="1" z="-0.09444" /> <scale x="0.09833" y="0.06852" z="0.08935" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="19.55" x="0" y="1" z="0" /> <translate x="16.3" y="0.4533" z="0" /> <rotate angle="274.3" x="-0.9126" y="1" z="0.4055" /> <scale x="0.07911" y="0.07629" z="0.061" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.1" x="0" y="1" z="0" /> <translate x="15.42" y="-0.8853" z="0" /> <rotate angle="128.8" x="-0.1767" y="1" z="-0.5972" /> <scale x="0.09994" y="0.06815" z="0.07163" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="111.8" x="0" y="1" z="0" /> <translate x="15.17" y="-0.2657" z="0" /> <rotate angle="185.5" x="-0.1099" y="1" z="0.8717" /> <scale x="0.1142" y="0.07204" z="0.08757" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126.5" x="0" y="1" z="0" /> <translate x="15.5" y="0.145" z="0" /> <rotate angle="273.8" x="-0.6616" y="1" z="0.3331" /> <scale x="0.08164" y="0.084" z="0.09332" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="215.5" x="0" y="1" z="0" /> <translate x="15.82" y="-0.1283" z="0" /> <rotate angle="129.8" x="-0.5871" y="1" z="-0.8793" /> <scale x="0.1306" y="0.07036" z="0.09518" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.1" x="0" y="1" z="0" /> <translate x="15.29" y="-0.1142" z="0" /> <rotate angle="60.51" x="-0.8564" y="1" z="-0.9784" /> <scale x="0.04489" y="0.03951" z="0.04604" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="357.2" x="0" y="1" z="0" /> <translate x="16.4" y="-0.3641" z="0" /> <rotate angle="39.17" x="-0.02225" y="1" z="-0.1315" /> <scale x="0.05375" y="0.04718" z="0.04937" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="68.33" x="0" y="1" z="0" /> <translate x="15.99" y="0.7847" z="0" /> <rotate angle="90.51" x="-0.508" y="1" z="-0.7227" /> <scale x="0.1055" y="0.09547" z="0.107" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="9.961" x="0" y="1" z="0" /> <translate x="16.45" y="0.04097" z="0" /> <rotate angle="304.5" x="0.8534" y="1" z="-0.6631" /> <scale x="0.1014" y="0.07792" z="0.1251" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="282.5" x="0" y="1" z="0" /> <translate x="16.56" y="-0.01501" z="0" /> <rotate angle="198.4" x="-0.2614" y="1" z="0.6628" /> <scale x="0.06766" y="0.04121" z="0.05214" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="86.18" x="0" y="1" z="0" /> <translate x="14.98" y="-0.3109" z="0" /> <rotate angle="325.9" x="0.8899" y="1" z="-0.01124" /> <scale x="0.09802" y="0.08446" z="0.1022" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.8" x="0" y="1" z="0" /> <translate x="15.21" y="-0.1415" z="0" /> <rotate angle="349.1" x="-0.8207" y="1" z="-0.9201" /> <scale x="0.05255" y="0.03142" z="0.04561" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="158.2" x="0" y="1" z="0" /> <translate x="15.28" y="0.4395" z="0" /> <rotate angle="283.3" x="-0.1491" y="1" z="-0.4335" /> <scale x="0.07372" y="0.09838" z="0.1275" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238.2" x="0" y="1" z="0" /> <translate x="15.93" y="-0.2801" z="0" /> <rotate angle="59.21" x="-0.4085" y="1" z="-0.1137" /> <scale x="0.0874" y="0.07395" z="0.09875" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.8" x="0" y="1" z="0" /> <translate x="15.6" y="0.1512" z="0" /> <rotate angle="349.7" x="0.8174" y="1" z="0.7308" /> <scale x="0.04325" y="0.04201" z="0.05622" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="350.8" x="0" y="1" z="0" /> <translate x="16.82" y="-0.4662" z="0" /> <rotate angle="205.6" x="0.9056" y="1" z="-0.03854" /> <scale x="0.05021" y="0.0383" z="0.03987" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="233" x="0" y="1" z="0" /> <translate x="15.5" y="-0.4371" z="0" /> <rotate angle="244.3" x="-0.1053" y="1" z="-0.8296" /> <scale x="0.08729" y="0.04333" z="0.05767" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="237.8" x="0" y="1" z="0" /> <translate x="15.64" y="-0.3174" z="0" /> <rotate angle="64.98" x="0.78" y="1" z="0.09623" /> <scale x="0.09111" y="0.06652" z="0.0674" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="40.42" x="0" y="1" z="0" /> <translate x="16.62" y="-0.1765" z="0" /> <rotate angle="176.1" x="0.108" y="1" z="-0.5469" /> <scale x="0.04755" y="0.05102" z="0.05345" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206.2" x="0" y="1" z="0" /> <translate x="15.13" y="-0.4648" z="0" /> <rotate angle="310.9" x="0.1011" y="1" z="0.4292" /> <scale x="0.04461" y="0.02972" z="0.04551" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="272.5" x="0" y="1" z="0" /> <translate x="15.13" y="-0.03859" z="0" /> <rotate angle="141.1" x="-0.6575" y="1" z="0.9201" /> <scale x="0.1463" y="0.08277" z="0.1547" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.7" x="0" y="1" z="0" /> <translate x="16.45" y="0.3953" z="0" /> <rotate angle="214" x="-0.5737" y="1" z="-0.4001" /> <scale x="0.03805" y="0.03384" z="0.03204" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="254.7" x="0" y="1" z="0" /> <translate x="15.75" y="0.4588" z="0" /> <rotate angle="330.3" x="0.7415" y="1" z="-0.664" /> <scale x="0.1287" y="0.1138" z="0.1245" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="268.4" x="0" y="1" z="0" /> <translate x="15.58" y="0.04519" z="0" /> <rotate angle="341.3" x="0.4436" y="1" z="-0.913" /> <scale x="0.08843" y="0.08564" z="0.1306" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="217.4" x="0" y="1" z="0" /> <translate x="15.1" y="-0.5268" z="0" /> <rotate angle="243.1" x="-0.4908" y="1" z="-0.6137" /> <scale x="0.1056" y="0.05768" z="0.1122" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="160.8" x="0" y="1" z="0" /> <translate x="16.58" y="-0.1499" z="0" /> <rotate angle="199.5" x="-0.4199" y="1" z="0.3743" /> <scale x="0.0321" y="0.03855" z="0.03398" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="137.1" x="0" y="1" z="0" /> <translate x="15.19" y="-0.08409" z="0" /> <rotate angle="341.6" x="-0.9724" y="1" z="-0.3153" /> <scale x="0.1215" y="0.104" z="0.1408" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="54.34" x="0" y="1" z="0" /> <translate x="15.9" y="0.4389" z="0" /> <rotate angle="141.3" x="-0.04849" y="1" z="-0.6834" /> <scale x="0.03496" y="0.04005" z="0.04784" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="304.2" x="0" y="1" z="0" /> <translate x="15.69" y="-0.4497" z="0" /> <rotate angle="77.87" x="0.788" y="1" z="0.1784" /> <scale x="0.1265" y="0.07474" z="0.1064" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.72" x="0" y="1" z="0" /> <translate x="15.24" y="-0.2524" z="0" /> <rotate angle="208.5" x="-0.3324" y="1" z="-0.959" /> <scale x="0.08575" y="0.06817" z="0.06468" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="165.4" x="0" y="1" z="0" /> <translate x="16.87" y="0.3013" z="0" /> <rotate angle="98.4" x="3.457e-06" y="1" z="-0.4759" /> <scale x="0.03472" y="0.03828" z="0.03807" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="204.8" x="0" y="1" z="0" /> <translate x="15.96" y="1.051" z="0" /> <rotate angle="278.7" x="0.2662" y="1" z="0.2692" /> <scale x="0.04464" y="0.03912" z="0.05269" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="130.6" x="0" y="1" z="0" /> <translate x="15.46" y="-0.2912" z="0" /> <rotate angle="109.4" x="0.5267" y="1" z="0.4791" /> <scale x="0.1365" y="0.1088" z="0.1237" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="183.2" x="0" y="1" z="0" /> <translate x="16.17" y="-0.2612" z="0" /> <rotate angle="355.8" x="-0.03707" y="1" z="-0.2654" /> <scale x="0.05635" y="0.05625" z="0.06842" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.63" x="0" y="1" z="0" /> <translate x="15.37" y="0.3575" z="0" /> <rotate angle="163.1" x="-0.109" y="1" z="0.1375" /> <scale x="0.05581" y="0.04307" z="0.08733" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="108.9" x="0" y="1" z="0" /> <translate x="15.24" y="0.2711" z="0" /> <rotate angle="122.6" x="0.8424" y="1" z="0.1667" /> <scale x="0.07698" y="0.0556" z="0.08555" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="28.81" x="0" y="1" z="0" /> <translate x="15.26" y="0.12" z="0" /> <rotate angle="154.2" x="0.7366" y="1" z="-0.8645" /> <scale x="0.1192" y="0.06852" z="0.1074" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.4" x="0" y="1" z="0" /> <translate x="16.7" y="-0.04372" z="0" /> <rotate angle="78.59" x="-0.2009" y="1" z="-0.5993" /> <scale x="0.03361" y="0.02976" z="0.04724" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="217" x="0" y="1" z="0" /> <translate x="16.63" y="0.2665" z="0" /> <rotate angle="216.4" x="-0.8414" y="1" z="0.6189" /> <scale x="0.08044" y="0.08786" z="0.1257" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="315.2" x="0" y="1" z="0" /> <translate x="15.58" y="0.1477" z="0" /> <rotate angle="76.4" x="-0.3465" y="1" z="0.4986" /> <scale x="0.1082" y="0.0756" z="0.1107" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="233.6" x="0" y="1" z="0" /> <translate x="15.71" y="0.1711" z="0" /> <rotate angle="16.37" x="0.2526" y="1" z="-0.331" /> <scale x="0.09127" y="0.06299" z="0.09591" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178" x="0" y="1" z="0" /> <translate x="16.1" y="-0.01721" z="0" /> <rotate angle="20.17" x="0.2279" y="1" z="0.4483" /> <scale x="0.05174" y="0.03404" z="0.05328" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.5" x="0" y="1" z="0" /> <translate x="15.09" y="0.3901" z="0" /> <rotate angle="293" x="-0.1535" y="1" z="0.07732" /> <scale x="0.04247" y="0.04902" z="0.04075" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.9" x="0" y="1" z="0" /> <translate x="16.01" y="-0.261" z="0" /> <rotate angle="274.8" x="0.552" y="1" z="-0.3815" /> <scale x="0.07987" y="0.04906" z="0.07863" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="278.1" x="0" y="1" z="0" /> <translate x="16.85" y="-0.3966" z="0" /> <rotate angle="47.47" x="-0.9819" y="1" z="-0.04847" /> <scale x="0.07004" y="0.06538" z="0.1022" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="235.9" x="0" y="1" z="0" /> <translate x="16.45" y="-0.6864" z="0" /> <rotate angle="48.29" x="-0.8797" y="1" z="0.003702" /> <scale x="0.06985" y="0.0385" z="0.04339" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.9" x="0" y="1" z="0" /> <translate x="15.26" y="0.8036" z="0" /> <rotate angle="265.6" x="0.8429" y="1" z="-0.6758" /> <scale x="0.1145" y="0.08219" z="0.1005" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="10.46" x="0" y="1" z="0" /> <translate x="16.46" y="0.04631" z="0" /> <rotate angle="165.6" x="-0.3523" y="1" z="0.807" /> <scale x="0.09184" y="0.06263" z="0.1002" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="38.81" x="0" y="1" z="0" /> <translate x="16.37" y="0.9933" z="0" /> <rotate angle="21.59" x="0.1284" y="1" z="-0.1801" /> <scale x="0.04989" y="0.03491" z="0.05591" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="330.9" x="0" y="1" z="0" /> <translate x="16.79" y="-0.1739" z="0" /> <rotate angle="73.15" x="0.5183" y="1" z="0.2854" /> <scale x="0.05374" y="0.04848" z="0.05257" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.4" x="0" y="1" z="0" /> <translate x="16.89" y="-0.1786" z="0" /> <rotate angle="312.9" x="-0.4654" y="1" z="0.5031" /> <scale x="0.06198" y="0.03943" z="0.07246" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="296.2" x="0" y="1" z="0" /> <translate x="15.46" y="-0.1978" z="0" /> <rotate angle="163.1" x="0.1584" y="1" z="0.7657" /> <scale x="0.09578" y="0.1049" z="0.1272" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="75.53" x="0" y="1" z="0" /> <translate x="16.67" y="0.3517" z="0" /> <rotate angle="311" x="0.9896" y="1" z="-0.4048" /> <scale x="0.08459" y="0.06847" z="0.05863" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="8.793" x="0" y="1" z="0" /> <translate x="15.12" y="0.04754" z="0" /> <rotate angle="60.75" x="0.3655" y="1" z="-0.8195" /> <scale x="0.09647" y="0.1092" z="0.09257" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="122.2" x="0" y="1" z="0" /> <translate x="16.74" y="-0.007734" z="0" /> <rotate angle="84.46" x="0.5842" y="1" z="0.3789" /> <scale x="0.1284" y="0.1036" z="0.07519" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="13.63" x="0" y="1" z="0" /> <translate x="15.91" y="0.04277" z="0" /> <rotate angle="316.3" x="-0.7591" y="1" z="-0.02529" /> <scale x="0.0352" y="0.04926" z="0.04399" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="48.89" x="0" y="1" z="0" /> <translate x="15.76" y="0.3689" z="0" /> <rotate angle="180.3" x="-0.7753" y="1" z="-0.2929" /> <scale x="0.06235" y="0.03699" z="0.06413" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178.7" x="0" y="1" z="0" /> <translate x="16.74" y="-0.1425" z="0" /> <rotate angle="63.8" x="-0.4707" y="1" z="-0.8622" /> <scale x="0.1563" y="0.1134" z="0.1098" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.55" x="0" y="1" z="0" /> <translate x="15.92" y="0.1976" z="0" /> <rotate angle="247.7" x="0.3062" y="1" z="0.08794" /> <scale x="0.07934" y="0.05717" z="0.0542" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.6" x="0" y="1" z="0" /> <translate x="16.28" y="0.7081" z="0" /> <rotate angle="350.3" x="-0.2258" y="1" z="-0.2292" /> <scale x="0.09828" y="0.07608" z="0.09952" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="147.6" x="0" y="1" z="0" /> <translate x="15.19" y="-0.0788" z="0" /> <rotate angle="91.68" x="0.2218" y="1" z="-0.2461" /> <scale x="0.09131" y="0.1095" z="0.1631" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="86.67" x="0" y="1" z="0" /> <translate x="15.3" y="0.502" z="0" /> <rotate angle="116.8" x="0.2924" y="1" z="0.0979" /> <scale x="0.1377" y="0.06852" z="0.1234" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="113.6" x="0" y="1" z="0" /> <translate x="16.84" y="0.4491" z="0" /> <rotate angle="213.2" x="0.9895" y="1" z="-0.5311" /> <scale x="0.04601" y="0.03773" z="0.04033" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="226.6" x="0" y="1" z="0" /> <translate x="16.39" y="-0.3999" z="0" /> <rotate angle="116" x="0.2578" y="1" z="0.08614" /> <scale x="0.07661" y="0.06374" z="0.08344" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="80.38" x="0" y="1" z="0" /> <translate x="16.12" y="0.3811" z="0" /> <rotate angle="187.9" x="-0.04676" y="1" z="-0.5576" /> <scale x="0.0795" y="0.05039" z="0.07233" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.15" x="0" y="1" z="0" /> <translate x="16.75" y="-0.4195" z="0" /> <rotate angle="295.9" x="-0.0794" y="1" z="0.2811" /> <scale x="0.1039" y="0.06083" z="0.07028" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.9" x="0" y="1" z="0" /> <translate x="16.69" y="-0.07661" z="0" /> <rotate angle="294.4" x="-0.7539" y="1" z="-0.6923" /> <scale x="0.08574" y="0.08887" z="0.1416" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="90.53" x="0" y="1" z="0" /> <translate x="15.11" y="-0.3919" z="0" /> <rotate angle="358.9" x="0.39" y="1" z="-0.1014" /> <scale x="0.08446" y="0.05521" z="0.08147" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172.2" x="0" y="1" z="0" /> <translate x="16.5" y="0.4946" z="0" /> <rotate angle="187.4" x="-0.5247" y="1" z="-0.2585" /> <scale x="0.08554" y="0.09444" z="0.09965" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="122.4" x="0" y="1" z="0" /> <translate x="15.66" y="0.2329" z="0" /> <rotate angle="98.85" x="-0.352" y="1" z="-0.5163" /> <scale x="0.06711" y="0.06133" z="0.1033" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.3" x="0" y="1" z="0" /> <translate x="15.08" y="0.02611" z="0" /> <rotate angle="285.2" x="0.2357" y="1" z="-0.2568" /> <scale x="0.1182" y="0.0662" z="0.09277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.8" x="0" y="1" z="0" /> <translate x="15.78" y="-0.3711" z="0" /> <rotate angle="126.8" x="-0.2293" y="1" z="0.1574" /> <scale x="0.06289" y="0.0572" z="0.07899" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.9" x="0" y="1" z="0" /> <translate x="15.28" y="0.4095" z="0" /> <rotate angle="118.6" x="-0.8584" y="1" z="0.5121" /> <scale x="0.1436" y="0.09543" z="0.1401" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="136.6" x="0" y="1" z="0" /> <translate x="15.95" y="-0.7531" z="0" /> <rotate angle="166.4" x="0.6792" y="1" z="-0.1702" /> <scale x="0.07735" y="0.09052" z="0.1057" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.5" x="0" y="1" z="0" /> <translate x="16.68" y="0.01609" z="0" /> <rotate angle="241.3" x="0.4809" y="1" z="-0.1966" /> <scale x="0.07917" y="0.06404" z="0.09509" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="14.61" x="0" y="1" z="0" /> <translate x="16.26" y="-0.5654" z="0" /> <rotate angle="294.3" x="-0.7966" y="1" z="-0.8235" /> <scale x="0.08425" y="0.07522" z="0.08156" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271.2" x="0" y="1" z="0" /> <translate x="16.03" y="-0.199" z="0" /> <rotate angle="19.72" x="0.382" y="1" z="-0.1642" /> <scale x="0.04983" y="0.03976" z="0.04449" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="210.2" x="0" y="1" z="0" /> <translate x="16.9" y="0.2894" z="0" /> <rotate angle="355.9" x="-0.4507" y="1" z="-0.4753" /> <scale x="0.04782" y="0.04286" z="0.03736" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="112.7" x="0" y="1" z="0" /> <translate x="15.41" y="-0.6479" z="0" /> <rotate angle="18.41" x="-0.391" y="1" z="0.7336" /> <scale x="0.1212" y="0.09435" z="0.1117" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.7" x="0" y="1" z="0" /> <translate x="16.61" y="-0.01046" z="0" /> <rotate angle="176" x="0.1676" y="1" z="-0.2685" /> <scale x="0.04568" y="0.0335" z="0.04373" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.5" x="0" y="1" z="0" /> <translate x="15.3" y="0.2349" z="0" /> <rotate angle="191.9" x="-0.1821" y="1" z="0.1299" /> <scale x="0.1269" y="0.07616" z="0.1091" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.5" x="0" y="1" z="0" /> <translate x="15.45" y="0.08298" z="0" /> <rotate angle="336.5" x="-0.1102" y="1" z="0.7561" /> <scale x="0.1228" y="0.08699" z="0.1011" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="20.78" x="0" y="1" z="0" /> <translate x="15.77" y="-0.2785" z="0" /> <rotate angle="214.7" x="-0.6397" y="1" z="0.8448" /> <scale x="0.07114" y="0.09218" z="0.07248" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202" x="0" y="1" z="0" /> <translate x="16.5" y="-0.5239" z="0" /> <rotate angle="52.48" x="0.8357" y="1" z="-0.5862" /> <scale x="0.08835" y="0.06895" z="0.1212" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36.31" x="0" y="1" z="0" /> <translate x="15.09" y="0.005869" z="0" /> <rotate angle="92.73" x="0.8118" y="1" z="0.3718" /> <scale x="0.1405" y="0.08469" z="0.1211" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="55.74" x="0" y="1" z="0" /> <translate x="15.01" y="-0.0342" z="0" /> <rotate angle="114.7" x="0.1211" y="1" z="-0.692" /> <scale x="0.101" y="0.07988" z="0.1209" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="328.3" x="0" y="1" z="0" /> <translate x="15.55" y="-0.09634" z="0" /> <rotate angle="140.9" x="-0.9341" y="1" z="-0.2401" /> <scale x="0.09155" y="0.1064" z="0.1491" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.7" x="0" y="1" z="0" /> <translate x="15.35" y="-0.1488" z="0" /> <rotate angle="41.17" x="0.657" y="1" z="-0.7557" /> <scale x="0.093" y="0.06315" z="0.09058" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.4" x="0" y="1" z="0" /> <translate x="16.89" y="-0.04396" z="0" /> <rotate angle="270.1" x="-0.006899" y="1" z="0.8597" /> <scale x="0.1265" y="0.08921" z="0.1132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="33.48" x="0" y="1" z="0" /> <translate x="15.87" y="0.3101" z="0" /> <rotate angle="321.5" x="0.6908" y="1" z="-0.5456" /> <scale x="0.06677" y="0.05815" z="0.07649" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.9" x="0" y="1" z="0" /> <translate x="14.96" y="-0.3563" z="0" /> <rotate angle="236.4" x="-0.8999" y="1" z="-0.3337" /> <scale x="0.1202" y="0.06927" z="0.1189" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="161.9" x="0" y="1" z="0" /> <translate x="15.39" y="-0.01055" z="0" /> <rotate angle="34.44" x="0.1031" y="1" z="0.576" /> <scale x="0.09747" y="0.06962" z="0.1148" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="214.4" x="0" y="1" z="0" /> <translate x="15.82" y="-0.2195" z="0" /> <rotate angle="47.51" x="0.156" y="1" z="-0.2943" /> <scale x="0.04338" y="0.02749" z="0.04683" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.9" x="0" y="1" z="0" /> <translate x="16.23" y="0.1099" z="0" /> <rotate angle="172.9" x="-0.7019" y="1" z="-0.812" /> <scale x="0.1121" y="0.1169" z="0.1527" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="316.5" x="0" y="1" z="0" /> <translate x="15.13" y="0.183" z="0" /> <rotate angle="59.05" x="0.07094" y="1" z="0.01357" /> <scale x="0.08648" y="0.05477" z="0.08302" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="132.1" x="0" y="1" z="0" /> <translate x="15.29" y="-0.1942" z="0" /> <rotate angle="320.6" x="-0.9698" y="1" z="0.8866" /> <scale x="0.04341" y="0.0488" z="0.0515" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175.8" x="0" y="1" z="0" /> <translate x="16.48" y="0.1343" z="0" /> <rotate angle="55.32" x="-0.4717" y="1" z="-0.9382" /> <scale x="0.1017" y="0.06318" z="0.105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="141.6" x="0" y="1" z="0" /> <translate x="15.94" y="-0.1918" z="0" /> <rotate angle="282.2" x="0.4216" y="1" z="-0.8757" /> <scale x="0.04983" y="0.03301" z="0.05031" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="88.47" x="0" y="1" z="0" /> <translate x="16.1" y="0.7107" z="0" /> <rotate angle="293.3" x="-0.3159" y="1" z="0.6211" /> <scale x="0.0931" y="0.1088" z="0.1433" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="166.2" x="0" y="1" z="0" /> <translate x="16.74" y="0.8291" z="0" /> <rotate angle="264.2" x="0.3576" y="1" z="-0.6975" /> <scale x="0.07278" y="0.04896" z="0.06528" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="124" x="0" y="1" z="0" /> <translate x="15.18" y="0.05617" z="0" /> <rotate angle="359" x="0.5832" y="1" z="-0.04055" /> <scale x="0.04811" y="0.04236" z="0.07436" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179" x="0" y="1" z="0" /> <translate x="16.46" y="0.4893" z="0" /> <rotate angle="283.2" x="-0.8152" y="1" z="0.4349" /> <scale x="0.07971" y="0.08269" z="0.1175" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="125.7" x="0" y="1" z="0" /> <translate x="15.22" y="-0.3188" z="0" /> <rotate angle="298.2" x="0.8743" y="1" z="0.8096" /> <scale x="0.1401" y="0.114" z="0.09912" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="268.2" x="0" y="1" z="0" /> <translate x="16.56" y="0.1505" z="0" /> <rotate angle="107.6" x="0.9219" y="1" z="0.06334" /> <scale x="0.09463" y="0.07235" z="0.0968" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="340.5" x="0" y="1" z="0" /> <translate x="15.13" y="-0.4427" z="0" /> <rotate angle="83.55" x="-0.604" y="1" z="-0.08419" /> <scale x="0.1491" y="0.08911" z="0.153" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="85.19" x="0" y="1" z="0" /> <translate x="15.88" y="0.446" z="0" /> <rotate angle="245.8" x="0.8834" y="1" z="0.6515" /> <scale x="0.0972" y="0.09495" z="0.1222" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146.2" x="0" y="1" z="0" /> <translate x="15.07" y="-0.2905" z="0" /> <rotate angle="301.1" x="0.5859" y="1" z="-0.991" /> <scale x="0.1186" y="0.07264" z="0.1043" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.1" x="0" y="1" z="0" /> <translate x="14.93" y="0.4918" z="0" /> <rotate angle="76.92" x="-0.2926" y="1" z="0.6891" /> <scale x="0.08256" y="0.06082" z="0.07001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="222.9" x="0" y="1" z="0" /> <translate x="15.48" y="0.41" z="0" /> <rotate angle="238" x="0.6143" y="1" z="-0.7586" /> <scale x="0.04133" y="0.04219" z="0.04625" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="245.9" x="0" y="1" z="0" /> <translate x="14.98" y="0.09878" z="0" /> <rotate angle="320.3" x="0.2205" y="1" z="0.7878" /> <scale x="0.08213" y="0.048" z="0.05377" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="142" x="0" y="1" z="0" /> <translate x="15.9" y="-0.2002" z="0" /> <rotate angle="299" x="-0.6756" y="1" z="0.05439" /> <scale x="0.1265" y="0.1254" z="0.1025" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.1269" x="0" y="1" z="0" /> <translate x="15.25" y="0.3626" z="0" /> <rotate angle="199" x="0.7245" y="1" z="0.02773" /> <scale x="0.09597" y="0.08361" z="0.08582" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="135.6" x="0" y="1" z="0" /> <translate x="16.76" y="-0.1305" z="0" /> <rotate angle="159.9" x="0.9157" y="1" z="-0.2764" /> <scale x="0.1325" y="0.07592" z="0.1294" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238" x="0" y="1" z="0" /> <translate x="16.16" y="-0.3024" z="0" /> <rotate angle="351.4" x="-0.886" y="1" z="0.6696" /> <scale x="0.1255" y="0.08064" z="0.09264" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.1" x="0" y="1" z="0" /> <translate x="16.01" y="0.2991" z="0" /> <rotate angle="269.9" x="-0.9298" y="1" z="-0.3496" /> <scale x="0.09239" y="0.0768" z="0.09132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.32" x="0" y="1" z="0" /> <translate x="16.81" y="0.1518" z="0" /> <rotate angle="269.1" x="0.283" y="1" z="-0.4383" /> <scale x="0.09716" y="0.05746" z="0.08687" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="274.5" x="0" y="1" z="0" /> <translate x="15.48" y="-0.1233" z="0" /> <rotate angle="289.8" x="0.353" y="1" z="-0.239" /> <scale x="0.08475" y="0.08821" z="0.09693" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="346.7" x="0" y="1" z="0" /> <translate x="16.32" y="-0.1025" z="0" /> <rotate angle="125" x="-0.7202" y="1" z="0.03199" /> <scale x="0.05703" y="0.05077" z="0.06418" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="315.9" x="0" y="1" z="0" /> <translate x="15.22" y="-0.2629" z="0" /> <rotate angle="107.1" x="-0.2341" y="1" z="0.9339" /> <scale x="0.08542" y="0.07715" z="0.07793" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="346.4" x="0" y="1" z="0" /> <translate x="15.27" y="-0.3062" z="0" /> <rotate angle="93.68" x="-0.2121" y="1" z="-0.229" /> <scale x="0.05155" y="0.04478" z="0.04419" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="346.9" x="0" y="1" z="0" /> <translate x="15.43" y="0.7818" z="0" /> <rotate angle="229.4" x="0.5573" y="1" z="-0.3705" /> <scale x="0.07267" y="0.04552" z="0.07016" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="54.75" x="0" y="1" z="0" /> <translate x="16.41" y="-0.4399" z="0" /> <rotate angle="330.3" x="0.05869" y="1" z="-0.4232" /> <scale x="0.1156" y="0.07127" z="0.09209" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="226.9" x="0" y="1" z="0" /> <translate x="15.42" y="0.08329" z="0" /> <rotate angle="127.3" x="0.8798" y="1" z="-0.469" /> <scale x="0.07931" y="0.1018" z="0.1138" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.62" x="0" y="1" z="0" /> <translate x="15.04" y="-0.5589" z="0" /> <rotate angle="110.5" x="0.2895" y="1" z="0.9346" /> <scale x="0.09574" y="0.09326" z="0.07746" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="228.2" x="0" y="1" z="0" /> <translate x="16.28" y="-0.176" z="0" /> <rotate angle="123" x="-0.2149" y="1" z="0.6115" /> <scale x="0.1028" y="0.1071" z="0.1257" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="125.9" x="0" y="1" z="0" /> <translate x="15.27" y="0.2984" z="0" /> <rotate angle="121.9" x="-0.8681" y="1" z="-0.1736" /> <scale x="0.09574" y="0.08348" z="0.0678" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="180.8" x="0" y="1" z="0" /> <translate x="16.6" y="-0.3113" z="0" /> <rotate angle="98.57" x="0.6896" y="1" z="0.5769" /> <scale x="0.1048" y="0.07623" z="0.1045" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="301.8" x="0" y="1" z="0" /> <translate x="15.2" y="-0.2774" z="0" /> <rotate angle="295.6" x="0.2977" y="1" z="0.7573" /> <scale x="0.1054" y="0.08161" z="0.09745" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="47.26" x="0" y="1" z="0" /> <translate x="16.31" y="-0.5165" z="0" /> <rotate angle="217.2" x="0.6485" y="1" z="-0.4539" /> <scale x="0.1103" y="0.07337" z="0.07651" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="76.71" x="0" y="1" z="0" /> <translate x="15.35" y="0.4368" z="0" /> <rotate angle="25.98" x="0.6772" y="1" z="-0.3497" /> <scale x="0.1509" y="0.09502" z="0.143" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="1.235" x="0" y="1" z="0" /> <translate x="16.16" y="0.2922" z="0" /> <rotate angle="199.8" x="0.6148" y="1" z="-0.9208" /> <scale x="0.0454" y="0.03273" z="0.05078" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.9" x="0" y="1" z="0" /> <translate x="15.12" y="0.07877" z="0" /> <rotate angle="285.6" x="-0.582" y="1" z="0.6788" /> <scale x="0.06345" y="0.05842" z="0.05866" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="291.1" x="0" y="1" z="0" /> <translate x="15.97" y="0.4868" z="0" /> <rotate angle="152.6" x="-0.8739" y="1" z="0.26" /> <scale x="0.04988" y="0.02613" z="0.04286" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="260.8" x="0" y="1" z="0" /> <translate x="16.07" y="-0.3394" z="0" /> <rotate angle="289.5" x="0.9227" y="1" z="-0.3411" /> <scale x="0.07772" y="0.08807" z="0.1206" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="355.1" x="0" y="1" z="0" /> <translate x="15.04" y="0.2462" z="0" /> <rotate angle="255" x="-0.09069" y="1" z="-0.3166" /> <scale x="0.06477" y="0.06488" z="0.09211" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="68.37" x="0" y="1" z="0" /> <translate x="15.71" y="-0.04676" z="0" /> <rotate angle="253.3" x="-0.6065" y="1" z="-0.4688" /> <scale x="0.1073" y="0.08238" z="0.08697" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="201.7" x="0" y="1" z="0" /> <translate x="16.3" y="0.2252" z="0" /> <rotate angle="260.1" x="0.439" y="1" z="-0.8745" /> <scale x="0.1465" y="0.1249" z="0.1597" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="74.03" x="0" y="1" z="0" /> <translate x="14.93" y="0.3665" z="0" /> <rotate angle="227.6" x="0.9829" y="1" z="-0.3885" /> <scale x="0.08301" y="0.07178" z="0.0772" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.93" x="0" y="1" z="0" /> <translate x="15.25" y="-0.4234" z="0" /> <rotate angle="36.77" x="-0.7866" y="1" z="-0.6922" /> <scale x="0.0892" y="0.06634" z="0.07003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.9" x="0" y="1" z="0" /> <translate x="15.84" y="0.7698" z="0" /> <rotate angle="39.19" x="0.1268" y="1" z="0.01587" /> <scale x="0.1099" y="0.1036" z="0.08666" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="75.34" x="0" y="1" z="0" /> <translate x="15.4" y="-0.04566" z="0" /> <rotate angle="353" x="-0.1265" y="1" z="0.4648" /> <scale x="0.05219" y="0.03705" z="0.05311" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.3" x="0" y="1" z="0" /> <translate x="16.52" y="0.1019" z="0" /> <rotate angle="3.285" x="0.6606" y="1" z="0.5721" /> <scale x="0.0341" y="0.03433" z="0.03817" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="166.9" x="0" y="1" z="0" /> <translate x="14.99" y="-0.1575" z="0" /> <rotate angle="224.8" x="0.7706" y="1" z="-0.03094" /> <scale x="0.1225" y="0.07541" z="0.1073" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.2" x="0" y="1" z="0" /> <translate x="15.31" y="0.03148" z="0" /> <rotate angle="71.97" x="-0.08719" y="1" z="0.1711" /> <scale x="0.05675" y="0.06226" z="0.05774" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="229.1" x="0" y="1" z="0" /> <translate x="16.31" y="0.7601" z="0" /> <rotate angle="169.4" x="-0.1996" y="1" z="0.3458" /> <scale x="0.05892" y="0.0708" z="0.05826" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="256.9" x="0" y="1" z="0" /> <translate x="15.38" y="-0.317" z="0" /> <rotate angle="22.59" x="-0.5228" y="1" z="0.9737" /> <scale x="0.06473" y="0.07945" z="0.08736" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.34" x="0" y="1" z="0" /> <translate x="15.68" y="-0.4337" z="0" /> <rotate angle="13.78" x="-0.8124" y="1" z="0.9523" /> <scale x="0.1325" y="0.09468" z="0.127" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="289" x="0" y="1" z="0" /> <translate x="14.98" y="0.2475" z="0" /> <rotate angle="229.9" x="0.8386" y="1" z="-0.4741" /> <scale x="0.1029" y="0.1075" z="0.1557" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="55.23" x="0" y="1" z="0" /> <translate x="14.94" y="0.07817" z="0" /> <rotate angle="67.3" x="0.6141" y="1" z="-0.6744" /> <scale x="0.08243" y="0.107" z="0.1218" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="184.4" x="0" y="1" z="0" /> <translate x="15.11" y="0.1691" z="0" /> <rotate angle="295.7" x="0.00495" y="1" z="0.2397" /> <scale x="0.0859" y="0.1152" z="0.1266" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="214" x="0" y="1" z="0" /> <translate x="16.5" y="-0.7152" z="0" /> <rotate angle="142.9" x="-0.9847" y="1" z="0.49" /> <scale x="0.03442" y="0.03844" z="0.04109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="8.666" x="0" y="1" z="0" /> <translate x="16.56" y="0.1461" z="0" /> <rotate angle="39.74" x="0.9529" y="1" z="0.09223" /> <scale x="0.05559" y="0.03482" z="0.04882" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126.9" x="0" y="1" z="0" /> <translate x="15.09" y="-0.3588" z="0" /> <rotate angle="132.3" x="-0.3946" y="1" z="0.5248" /> <scale x="0.1279" y="0.0993" z="0.08043" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="53.22" x="0" y="1" z="0" /> <translate x="16.11" y="0.5936" z="0" /> <rotate angle="215.6" x="0.04025" y="1" z="-0.08875" /> <scale x="0.03027" y="0.02622" z="0.04532" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146.7" x="0" y="1" z="0" /> <translate x="16.12" y="-0.08041" z="0" /> <rotate angle="328.6" x="0.6744" y="1" z="0.4333" /> <scale x="0.1229" y="0.08785" z="0.1159" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.02" x="0" y="1" z="0" /> <translate x="16.26" y="0.2184" z="0" /> <rotate angle="254.3" x="-0.4947" y="1" z="-0.3989" /> <scale x="0.09616" y="0.1163" z="0.1149" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="125.5" x="0" y="1" z="0" /> <translate x="15.55" y="-0.3006" z="0" /> <rotate angle="335.6" x="0.5247" y="1" z="0.6736" /> <scale x="0.04686" y="0.04815" z="0.05301" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="357.9" x="0" y="1" z="0" /> <translate x="16.4" y="-0.04018" z="0" /> <rotate angle="331.5" x="-0.3426" y="1" z="0.5408" /> <scale x="0.05495" y="0.05339" z="0.09499" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279" x="0" y="1" z="0" /> <translate x="16.68" y="0.2623" z="0" /> <rotate angle="112.9" x="0.254" y="1" z="-0.2657" /> <scale x="0.1137" y="0.07159" z="0.1333" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="193.4" x="0" y="1" z="0" /> <translate x="16.83" y="0.2282" z="0" /> <rotate angle="329" x="0.3796" y="1" z="0.9349" /> <scale x="0.1008" y="0.09605" z="0.09303" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="32.27" x="0" y="1" z="0" /> <translate x="15.32" y="0.3652" z="0" /> <rotate angle="257.7" x="0.9794" y="1" z="-0.6474" /> <scale x="0.08193" y="0.03988" z="0.05639" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="157.7" x="0" y="1" z="0" /> <translate x="16.27" y="-0.2112" z="0" /> <rotate angle="248.8" x="-0.5816" y="1" z="-0.481" /> <scale x="0.09152" y="0.07575" z="0.07724" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347.2" x="0" y="1" z="0" /> <translate x="16.19" y="-0.5396" z="0" /> <rotate angle="109.4" x="-0.8721" y="1" z="-0.8662" /> <scale x="0.1019" y="0.07821" z="0.1041" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="5.233" x="0" y="1" z="0" /> <translate x="15.62" y="0.1073" z="0" /> <rotate angle="277" x="-0.6442" y="1" z="-0.7998" /> <scale x="0.1082" y="0.07388" z="0.07296" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="109.1" x="0" y="1" z="0" /> <translate x="15.72" y="0.1335" z="0" /> <rotate angle="335.6" x="-0.3153" y="1" z="0.6646" /> <scale x="0.09868" y="0.09097" z="0.07725" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.05" x="0" y="1" z="0" /> <translate x="16.56" y="0.1022" z="0" /> <rotate angle="68.38" x="0.8098" y="1" z="-0.6839" /> <scale x="0.1238" y="0.07982" z="0.07924" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="237.3" x="0" y="1" z="0" /> <translate x="16.07" y="0.6802" z="0" /> <rotate angle="353.8" x="-0.234" y="1" z="0.3045" /> <scale x="0.08044" y="0.06542" z="0.07545" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.1" x="0" y="1" z="0" /> <translate x="15.35" y="0.05553" z="0" /> <rotate angle="260.2" x="-0.7233" y="1" z="0.576" /> <scale x="0.09082" y="0.115" z="0.1072" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="90.59" x="0" y="1" z="0" /> <translate x="15.63" y="0.02395" z="0" /> <rotate angle="102.7" x="-0.2385" y="1" z="0.5296" /> <scale x="0.06678" y="0.06089" z="0.1025" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="80.63" x="0" y="1" z="0" /> <translate x="15.29" y="0.06666" z="0" /> <rotate angle="18.21" x="0.3273" y="1" z="0.6728" /> <scale x="0.07907" y="0.05748" z="0.08905" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="84.53" x="0" y="1" z="0" /> <translate x="14.96" y="0.3381" z="0" /> <rotate angle="33.74" x="-0.7645" y="1" z="-0.04096" /> <scale x="0.06114" y="0.06229" z="0.08953" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="62.57" x="0" y="1" z="0" /> <translate x="15.36" y="-0.1634" z="0" /> <rotate angle="199.7" x="-0.857" y="1" z="-0.5552" /> <scale x="0.04227" y="0.03632" z="0.05819" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="267.9" x="0" y="1" z="0" /> <translate x="16.03" y="0.06438" z="0" /> <rotate angle="339.7" x="0.04968" y="1" z="-0.5205" /> <scale x="0.1512" y="0.1116" z="0.09064" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="61.43" x="0" y="1" z="0" /> <translate x="16.63" y="0.03413" z="0" /> <rotate angle="26.8" x="-0.09397" y="1" z="-0.3644" /> <scale x="0.08013" y="0.0501" z="0.07274" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="73.92" x="0" y="1" z="0" /> <translate x="16.23" y="0.1417" z="0" /> <rotate angle="64.79" x="-0.9782" y="1" z="0.3059" /> <scale x="0.05597" y="0.07205" z="0.07171" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="185.3" x="0" y="1" z="0" /> <translate x="14.95" y="-0.5649" z="0" /> <rotate angle="234.4" x="-0.7099" y="1" z="0.6073" /> <scale x="0.07425" y="0.07064" z="0.0939" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="340.4" x="0" y="1" z="0" /> <translate x="16.38" y="0.1066" z="0" /> <rotate angle="81.68" x="0.1959" y="1" z="0.8032" /> <scale x="0.1079" y="0.1126" z="0.09479" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="29.51" x="0" y="1" z="0" /> <translate x="15.33" y="0.3668" z="0" /> <rotate angle="338.2" x="-0.196" y="1" z="0.3582" /> <scale x="0.0429" y="0.04736" z="0.05527" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.54" x="0" y="1" z="0" /> <translate x="16.8" y="0.08419" z="0" /> <rotate angle="177.2" x="0.9837" y="1" z="0.2424" /> <scale x="0.06014" y="0.04907" z="0.07738" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="77.9" x="0" y="1" z="0" /> <translate x="16.57" y="0.4108" z="0" /> <rotate angle="146.5" x="-0.3137" y="1" z="0.3373" /> <scale x="0.06777" y="0.07983" z="0.07242" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="8.264" x="0" y="1" z="0" /> <translate x="15.65" y="1.318" z="0" /> <rotate angle="92.83" x="-0.09168" y="1" z="0.1237" /> <scale x="0.06533" y="0.03276" z="0.05811" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="256.2" x="0" y="1" z="0" /> <translate x="15.17" y="0.01065" z="0" /> <rotate angle="209.3" x="0.7731" y="1" z="-0.8861" /> <scale x="0.09981" y="0.08279" z="0.1281" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="84.35" x="0" y="1" z="0" /> <translate x="15.23" y="0.1771" z="0" /> <rotate angle="238.2" x="0.7204" y="1" z="0.9139" /> <scale x="0.09006" y="0.07079" z="0.1143" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="96.82" x="0" y="1" z="0" /> <translate x="16.78" y="-0.09531" z="0" /> <rotate angle="104" x="0.9338" y="1" z="0.7409" /> <scale x="0.09327" y="0.07425" z="0.1069" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="151.2" x="0" y="1" z="0" /> <translate x="15.96" y="0.06239" z="0" /> <rotate angle="41.97" x="-0.5125" y="1" z="0.3162" /> <scale x="0.1378" y="0.1003" z="0.1173" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.1" x="0" y="1" z="0" /> <translate x="16.5" y="0.7212" z="0" /> <rotate angle="65.35" x="0.3842" y="1" z="-0.4887" /> <scale x="0.04275" y="0.05499" z="0.05976" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="85.16" x="0" y="1" z="0" /> <translate x="15.63" y="-0.5325" z="0" /> <rotate angle="224.7" x="-0.05664" y="1" z="0.3442" /> <scale x="0.09642" y="0.05485" z="0.09976" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="287.9" x="0" y="1" z="0" /> <translate x="14.92" y="-0.5206" z="0" /> <rotate angle="282.8" x="-0.5342" y="1" z="-0.1387" /> <scale x="0.113" y="0.06978" z="0.1324" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="344.8" x="0" y="1" z="0" /> <translate x="15.31" y="0.08129" z="0" /> <rotate angle="264.7" x="-0.2806" y="1" z="0.3267" /> <scale x="0.0981" y="0.07375" z="0.06449" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="276.1" x="0" y="1" z="0" /> <translate x="15.15" y="0.04176" z="0" /> <rotate angle="151.5" x="-0.8444" y="1" z="0.1647" /> <scale x="0.04613" y="0.04184" z="0.06034" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="339.3" x="0" y="1" z="0" /> <translate x="16.05" y="0.2399" z="0" /> <rotate angle="173.4" x="-0.9648" y="1" z="0.3519" /> <scale x="0.08084" y="0.0558" z="0.05799" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="57.94" x="0" y="1" z="0" /> <translate x="15.64" y="0.5807" z="0" /> <rotate angle="347.9" x="-0.6074" y="1" z="0.5324" /> <scale x="0.125" y="0.09836" z="0.1294" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="108.3" x="0" y="1" z="0" /> <translate x="15.41" y="-0.1395" z="0" /> <rotate angle="212" x="-0.6034" y="1" z="-0.97" /> <scale x="0.1209" y="0.1071" z="0.1396" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="192.5" x="0" y="1" z="0" /> <translate x="16.35" y="-0.01874" z="0" /> <rotate angle="82.79" x="-0.4697" y="1" z="0.4222" /> <scale x="0.0325" y="0.03551" z="0.02839" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="355.4" x="0" y="1" z="0" /> <translate x="14.94" y="0.1321" z="0" /> <rotate angle="120.7" x="0.04465" y="1" z="-0.3597" /> <scale x="0.06339" y="0.04968" z="0.03968" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="150.3" x="0" y="1" z="0" /> <translate x="15.86" y="-0.006296" z="0" /> <rotate angle="250.8" x="-0.4741" y="1" z="0.5835" /> <scale x="0.03792" y="0.03027" z="0.05109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="262.4" x="0" y="1" z="0" /> <translate x="15.58" y="0.1175" z="0" /> <rotate angle="18.45" x="-0.6922" y="1" z="0.3853" /> <scale x="0.06851" y="0.08187" z="0.08731" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.7" x="0" y="1" z="0" /> <translate x="16.33" y="0.08064" z="0" /> <rotate angle="254.8" x="0.608" y="1" z="0.5825" /> <scale x="0.08487" y="0.09361" z="0.0914" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.25" x="0" y="1" z="0" /> <translate x="15.09" y="0.62" z="0" /> <rotate angle="209.7" x="-0.7842" y="1" z="0.2679" /> <scale x="0.1036" y="0.06534" z="0.08133" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="86.73" x="0" y="1" z="0" /> <translate x="15.42" y="-0.383" z="0" /> <rotate angle="104.7" x="0.2796" y="1" z="0.3824" /> <scale x="0.07559" y="0.0936" z="0.08759" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="221.3" x="0" y="1" z="0" /> <translate x="16.7" y="0.1998" z="0" /> <rotate angle="56.64" x="-0.5474" y="1" z="0.5426" /> <scale x="0.0518" y="0.05053" z="0.05003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.7" x="0" y="1" z="0" /> <translate x="16.33" y="0.6017" z="0" /> <rotate angle="219.3" x="-0.8217" y="1" z="-0.9018" /> <scale x="0.06036" y="0.0603" z="0.04978" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="184.9" x="0" y="1" z="0" /> <translate x="15.2" y="-0.1597" z="0" /> <rotate angle="43.05" x="0.0136" y="1" z="0.04259" /> <scale x="0.1519" y="0.09719" z="0.1014" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="130.6" x="0" y="1" z="0" /> <translate x="16.33" y="-0.5947" z="0" /> <rotate angle="90.94" x="0.3371" y="1" z="-0.5562" /> <scale x="0.03677" y="0.03741" z="0.04907" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="114.6" x="0" y="1" z="0" /> <translate x="15.85" y="-0.1106" z="0" /> <rotate angle="333.9" x="0.8678" y="1" z="0.2375" /> <scale x="0.121" y="0.07794" z="0.1008" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="37.78" x="0" y="1" z="0" /> <translate x="15.81" y="-0.1846" z="0" /> <rotate angle="167.7" x="0.2387" y="1" z="-0.4" /> <scale x="0.05588" y="0.0418" z="0.03371" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="24.67" x="0" y="1" z="0" /> <translate x="16.4" y="-0.2143" z="0" /> <rotate angle="33.85" x="0.927" y="1" z="-0.8975" /> <scale x="0.1053" y="0.06937" z="0.1024" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="103.7" x="0" y="1" z="0" /> <translate x="16.44" y="0.1098" z="0" /> <rotate angle="60.88" x="-0.6526" y="1" z="0.5299" /> <scale x="0.03701" y="0.03768" z="0.05562" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="153.3" x="0" y="1" z="0" /> <translate x="15.58" y="0.1247" z="0" /> <rotate angle="93.44" x="0.4813" y="1" z="0.7835" /> <scale x="0.04321" y="0.05052" z="0.03935" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="325.5" x="0" y="1" z="0" /> <translate x="15.85" y="0.4587" z="0" /> <rotate angle="46.67" x="-0.6127" y="1" z="0.9165" /> <scale x="0.06461" y="0.05849" z="0.07525" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="38.52" x="0" y="1" z="0" /> <translate x="16.53" y="-0.1289" z="0" /> <rotate angle="356.6" x="-0.703" y="1" z="0.7091" /> <scale x="0.05983" y="0.04949" z="0.06919" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="115.6" x="0" y="1" z="0" /> <translate x="15.25" y="-0.01057" z="0" /> <rotate angle="207" x="-0.9792" y="1" z="0.5269" /> <scale x="0.05409" y="0.05282" z="0.06927" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="218.3" x="0" y="1" z="0" /> <translate x="16.7" y="-0.3198" z="0" /> <rotate angle="95.75" x="-0.2683" y="1" z="-0.2507" /> <scale x="0.1126" y="0.1181" z="0.1497" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="127" x="0" y="1" z="0" /> <translate x="15.66" y="0.1933" z="0" /> <rotate angle="272" x="-0.5113" y="1" z="0.8392" /> <scale x="0.1153" y="0.1041" z="0.1502" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="289.5" x="0" y="1" z="0" /> <translate x="16.88" y="0.1604" z="0" /> <rotate angle="236.1" x="-0.2387" y="1" z="0.6794" /> <scale x="0.1217" y="0.09763" z="0.0899" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="48.09" x="0" y="1" z="0" /> <translate x="15.98" y="-0.3352" z="0" /> <rotate angle="50.07" x="0.8765" y="1" z="0.4885" /> <scale x="0.08574" y="0.06675" z="0.08723" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="243.7" x="0" y="1" z="0" /> <translate x="16.2" y="0.5555" z="0" /> <rotate angle="122.2" x="0.5658" y="1" z="0.5645" /> <scale x="0.05416" y="0.0363" z="0.04314" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="313.1" x="0" y="1" z="0" /> <translate x="15.33" y="-0.1427" z="0" /> <rotate angle="81.75" x="-0.8587" y="1" z="-0.8647" /> <scale x="0.04395" y="0.02993" z="0.05776" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="266.8" x="0" y="1" z="0" /> <translate x="15.3" y="0.2234" z="0" /> <rotate angle="111.6" x="0.2646" y="1" z="0.7895" /> <scale x="0.07678" y="0.07514" z="0.1038" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="169.4" x="0" y="1" z="0" /> <translate x="16.7" y="-0.03085" z="0" /> <rotate angle="298.5" x="0.03707" y="1" z="-0.03195" /> <scale x="0.1239" y="0.07622" z="0.1249" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="149.9" x="0" y="1" z="0" /> <translate x="16.66" y="-0.3008" z="0" /> <rotate angle="345.1" x="0.3918" y="1" z="-0.7503" /> <scale x="0.08239" y="0.07442" z="0.0917" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="329.2" x="0" y="1" z="0" /> <translate x="14.97" y="-0.3134" z="0" /> <rotate angle="295.3" x="0.5777" y="1" z="-0.2868" /> <scale x="0.1001" y="0.06661" z="0.1061" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="80.04" x="0" y="1" z="0" /> <translate x="16.39" y="-0.2013" z="0" /> <rotate angle="156" x="-0.2388" y="1" z="0.4197" /> <scale x="0.09325" y="0.1069" z="0.1453" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="334.7" x="0" y="1" z="0" /> <translate x="15.3" y="-0.09991" z="0" /> <rotate angle="240.6" x="-0.7135" y="1" z="0.9133" /> <scale x="0.086" y="0.0867" z="0.1059" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="360" x="0" y="1" z="0" /> <translate x="16.02" y="0.2963" z="0" /> <rotate angle="273.4" x="0.7369" y="1" z="-0.2766" /> <scale x="0.09037" y="0.1076" z="0.115" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.6" x="0" y="1" z="0" /> <translate x="15.31" y="0.4091" z="0" /> <rotate angle="335.7" x="0.1199" y="1" z="-0.7126" /> <scale x="0.1499" y="0.1187" z="0.1217" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="227.2" x="0" y="1" z="0" /> <translate x="16.51" y="0.06064" z="0" /> <rotate angle="151.3" x="0.02645" y="1" z="-0.06342" /> <scale x="0.08293" y="0.05499" z="0.06764" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="33.25" x="0" y="1" z="0" /> <translate x="14.91" y="-0.2985" z="0" /> <rotate angle="63.17" x="0.2058" y="1" z="0.8083" /> <scale x="0.09042" y="0.07539" z="0.1084" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.72" x="0" y="1" z="0" /> <translate x="16.07" y="0.4691" z="0" /> <rotate angle="98.11" x="0.6767" y="1" z="0.8502" /> <scale x="0.1206" y="0.09279" z="0.1181" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="18.92" x="0" y="1" z="0" /> <translate x="16.79" y="-0.1392" z="0" /> <rotate angle="165.6" x="0.2774" y="1" z="0.9952" /> <scale x="0.05451" y="0.0403" z="0.03633" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="121" x="0" y="1" z="0" /> <translate x="16.43" y="0.05246" z="0" /> <rotate angle="222.6" x="-0.3936" y="1" z="-0.6761" /> <scale x="0.05085" y="0.04124" z="0.05871" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.66" x="0" y="1" z="0" /> <translate x="15.07" y="0.1067" z="0" /> <rotate angle="350.3" x="-0.0275" y="1" z="0.8896" /> <scale x="0.0692" y="0.06764" z="0.08233" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="169.7" x="0" y="1" z="0" /> <translate x="15.3" y="0.2857" z="0" /> <rotate angle="252.5" x="0.934" y="1" z="-0.1932" /> <scale x="0.07339" y="0.06228" z="0.0694" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="127.5" x="0" y="1" z="0" /> <translate x="15.75" y="-0.3206" z="0" /> <rotate angle="2.308" x="0.699" y="1" z="0.4569" /> <scale x="0.05957" y="0.07119" z="0.07855" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="127.6" x="0" y="1" z="0" /> <translate x="16.16" y="0.4298" z="0" /> <rotate angle="199.5" x="0.3255" y="1" z="0.4701" /> <scale x="0.1156" y="0.09494" z="0.108" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="341.7" x="0" y="1" z="0" /> <translate x="15.19" y="-0.4548" z="0" /> <rotate angle="340.1" x="0.09878" y="1" z="-0.195" /> <scale x="0.1172" y="0.09684" z="0.1005" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="65.67" x="0" y="1" z="0" /> <translate x="15.13" y="0.5104" z="0" /> <rotate angle="172.7" x="-0.008603" y="1" z="-0.2731" /> <scale x="0.1426" y="0.07376" z="0.108" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="322.3" x="0" y="1" z="0" /> <translate x="15.6" y="-0.7896" z="0" /> <rotate angle="219.3" x="0.5719" y="1" z="-0.4788" /> <scale x="0.09617" y="0.07149" z="0.09092" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="133.4" x="0" y="1" z="0" /> <translate x="15.67" y="-0.1608" z="0" /> <rotate angle="119.7" x="0.6429" y="1" z="-0.6796" /> <scale x="0.09066" y="0.05926" z="0.06288" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.4" x="0" y="1" z="0" /> <translate x="14.94" y="0.04286" z="0" /> <rotate angle="94.98" x="0.4668" y="1" z="0.4403" /> <scale x="0.08867" y="0.07776" z="0.08264" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="327.7" x="0" y="1" z="0" /> <translate x="16.79" y="0.1148" z="0" /> <rotate angle="156.3" x="-0.6141" y="1" z="0.4961" /> <scale x="0.1123" y="0.05696" z="0.1124" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="309.1" x="0" y="1" z="0" /> <translate x="15.67" y="0.5926" z="0" /> <rotate angle="20.14" x="-0.7515" y="1" z="-0.9564" /> <scale x="0.1141" y="0.1068" z="0.07794" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="255" x="0" y="1" z="0" /> <translate x="16.16" y="0.3928" z="0" /> <rotate angle="242.1" x="0.9391" y="1" z="-0.2787" /> <scale x="0.03995" y="0.03369" z="0.0534" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="352.4" x="0" y="1" z="0" /> <translate x="15.77" y="-0.2071" z="0" /> <rotate angle="63.04" x="-0.6402" y="1" z="-0.6955" /> <scale x="0.07829" y="0.06081" z="0.06847" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126.4" x="0" y="1" z="0" /> <translate x="16.37" y="0.1694" z="0" /> <rotate angle="158.2" x="0.5818" y="1" z="0.1514" /> <scale x="0.04613" y="0.03952" z="0.03263" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.6" x="0" y="1" z="0" /> <translate x="16.66" y="-0.2555" z="0" /> <rotate angle="201.9" x="-0.7151" y="1" z="-0.6499" /> <scale x="0.09575" y="0.07138" z="0.09446" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138" x="0" y="1" z="0" /> <translate x="16.28" y="-0.1881" z="0" /> <rotate angle="2.02" x="0.5962" y="1" z="-0.1718" /> <scale x="0.04774" y="0.03695" z="0.04077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241" x="0" y="1" z="0" /> <translate x="16.04" y="-0.04859" z="0" /> <rotate angle="113.9" x="-0.2468" y="1" z="-0.4621" /> <scale x="0.1609" y="0.1228" z="0.1351" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="325.4" x="0" y="1" z="0" /> <translate x="16.48" y="-0.3555" z="0" /> <rotate angle="114.6" x="0.5151" y="1" z="-0.4754" /> <scale x="0.1323" y="0.1105" z="0.1234" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="219.9" x="0" y="1" z="0" /> <translate x="15.22" y="0.2538" z="0" /> <rotate angle="272.5" x="-0.7018" y="1" z="0.5221" /> <scale x="0.08119" y="0.04101" z="0.08148" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206.4" x="0" y="1" z="0" /> <translate x="16.71" y="-0.3161" z="0" /> <rotate angle="279.7" x="-0.7942" y="1" z="-0.4467" /> <scale x="0.08874" y="0.09031" z="0.06981" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="40.93" x="0" y="1" z="0" /> <translate x="16.64" y="-0.5262" z="0" /> <rotate angle="177.8" x="0.4436" y="1" z="-0.571" /> <scale x="0.07181" y="0.05423" z="0.04786" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="235.6" x="0" y="1" z="0" /> <translate x="15.46" y="0.2015" z="0" /> <rotate angle="153.6" x="0.1435" y="1" z="0.617" /> <scale x="0.09183" y="0.07168" z="0.09526" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="273.1" x="0" y="1" z="0" /> <translate x="15.81" y="0.2321" z="0" /> <rotate angle="52.16" x="0.3591" y="1" z="-0.8929" /> <scale x="0.1234" y="0.08125" z="0.1443" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="355.8" x="0" y="1" z="0" /> <translate x="15.98" y="-0.268" z="0" /> <rotate angle="89.68" x="0.6299" y="1" z="-0.9335" /> <scale x="0.08304" y="0.09115" z="0.09873" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172" x="0" y="1" z="0" /> <translate x="15.07" y="0.4404" z="0" /> <rotate angle="262.5" x="-0.3135" y="1" z="0.8656" /> <scale x="0.04218" y="0.03394" z="0.04875" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="66.71" x="0" y="1" z="0" /> <translate x="15.17" y="-0.5951" z="0" /> <rotate angle="121.1" x="-0.6724" y="1" z="0.8598" /> <scale x="0.08749" y="0.07642" z="0.1133" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.6" x="0" y="1" z="0" /> <translate x="16.47" y="-0.0008998" z="0" /> <rotate angle="277.6" x="0.2616" y="1" z="0.06592" /> <scale x="0.07451" y="0.05063" z="0.07684" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="307.7" x="0" y="1" z="0" /> <translate x="15.79" y="0.7728" z="0" /> <rotate angle="268.1" x="-0.5359" y="1" z="-0.07335" /> <scale x="0.06098" y="0.04505" z="0.05418" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="296.3" x="0" y="1" z="0" /> <translate x="16.82" y="0.1834" z="0" /> <rotate angle="49.36" x="-0.05945" y="1" z="-0.01368" /> <scale x="0.1048" y="0.07739" z="0.0813" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="96.42" x="0" y="1" z="0" /> <translate x="15.63" y="-0.09603" z="0" /> <rotate angle="319" x="-0.2646" y="1" z="0.9196" /> <scale x="0.104" y="0.0751" z="0.07165" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353.4" x="0" y="1" z="0" /> <translate x="15.18" y="-0.794" z="0" /> <rotate angle="73.65" x="-0.752" y="1" z="-0.4315" /> <scale x="0.07678" y="0.05416" z="0.05354" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="226.6" x="0" y="1" z="0" /> <translate x="16.03" y="-0.4515" z="0" /> <rotate angle="228.2" x="0.08647" y="1" z="0.7251" /> <scale x="0.1393" y="0.09337" z="0.1591" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241.2" x="0" y="1" z="0" /> <translate x="15.62" y="-0.2339" z="0" /> <rotate angle="3.543" x="0.1063" y="1" z="-0.5885" /> <scale x="0.1077" y="0.1259" z="0.09398" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.7" x="0" y="1" z="0" /> <translate x="15.14" y="-0.181" z="0" /> <rotate angle="357.2" x="0.3564" y="1" z="0.4264" /> <scale x="0.127" y="0.1008" z="0.1448" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.6391" x="0" y="1" z="0" /> <translate x="15" y="-0.8263" z="0" /> <rotate angle="324.9" x="0.179" y="1" z="0.6487" /> <scale x="0.07097" y="0.04114" z="0.06472" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.705" x="0" y="1" z="0" /> <translate x="15.3" y="0.4109" z="0" /> <rotate angle="96.28" x="0.761" y="1" z="0.03112" /> <scale x="0.06732" y="0.03596" z="0.07068" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.5" x="0" y="1" z="0" /> <translate x="16.83" y="-0.4477" z="0" /> <rotate angle="268.6" x="-0.4592" y="1" z="-0.7042" /> <scale x="0.05519" y="0.04571" z="0.03529" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="131.1" x="0" y="1" z="0" /> <translate x="16.22" y="0.304" z="0" /> <rotate angle="235.2" x="-0.6778" y="1" z="0.4521" /> <scale x="0.1631" y="0.1255" z="0.1351" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="198.5" x="0" y="1" z="0" /> <translate x="15.62" y="0.2174" z="0" /> <rotate angle="288.3" x="-0.6799" y="1" z="0.005605" /> <scale x="0.04193" y="0.0348" z="0.05555" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206.8" x="0" y="1" z="0" /> <translate x="16.02" y="-0.1578" z="0" /> <rotate angle="152.2" x="-0.5265" y="1" z="0.5137" /> <scale x="0.07916" y="0.04675" z="0.05669" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.09" x="0" y="1" z="0" /> <translate x="16.55" y="0.008259" z="0" /> <rotate angle="80.04" x="0.34" y="1" z="0.6694" /> <scale x="0.07737" y="0.06092" z="0.09617" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.9" x="0" y="1" z="0" /> <translate x="15.91" y="0.1541" z="0" /> <rotate angle="29.58" x="-0.3367" y="1" z="-0.8223" /> <scale x="0.1308" y="0.08279" z="0.09132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="233.6" x="0" y="1" z="0" /> <translate x="15.75" y="-0.1507" z="0" /> <rotate angle="116.7" x="0.8198" y="1" z="0.4124" /> <scale x="0.1052" y="0.08227" z="0.1098" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="154.4" x="0" y="1" z="0" /> <translate x="15.23" y="0.3913" z="0" /> <rotate angle="56.37" x="0.2504" y="1" z="-0.8832" /> <scale x="0.0341" y="0.0414" z="0.048" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.5" x="0" y="1" z="0" /> <translate x="15.57" y="0.4611" z="0" /> <rotate angle="156" x="0.3225" y="1" z="-0.8171" /> <scale x="0.1052" y="0.06973" z="0.1151" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="324.9" x="0" y="1" z="0" /> <translate x="14.91" y="0.346" z="0" /> <rotate angle="247.5" x="0.9877" y="1" z="-0.3301" /> <scale x="0.05638" y="0.04079" z="0.0452" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.84" x="0" y="1" z="0" /> <translate x="16.24" y="0.0607" z="0" /> <rotate angle="195.5" x="0.9812" y="1" z="0.8399" /> <scale x="0.09772" y="0.06753" z="0.07568" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="35.96" x="0" y="1" z="0" /> <translate x="15.9" y="0.349" z="0" /> <rotate angle="291.2" x="-0.4161" y="1" z="0.8678" /> <scale x="0.06855" y="0.07287" z="0.08374" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="293.2" x="0" y="1" z="0" /> <translate x="15.85" y="0.254" z="0" /> <rotate angle="351.5" x="-0.9095" y="1" z="0.4305" /> <scale x="0.05717" y="0.04521" z="0.05385" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.3" x="0" y="1" z="0" /> <translate x="15.13" y="0.3122" z="0" /> <rotate angle="125.3" x="0.3909" y="1" z="-0.2666" /> <scale x="0.05051" y="0.05748" z="0.07821" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="256.4" x="0" y="1" z="0" /> <translate x="15.45" y="0.3722" z="0" /> <rotate angle="229.2" x="-0.6892" y="1" z="0.7441" /> <scale x="0.03044" y="0.03591" z="0.04915" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="258.1" x="0" y="1" z="0" /> <translate x="15.13" y="-0.0514" z="0" /> <rotate angle="127.3" x="0.7493" y="1" z="0.9927" /> <scale x="0.08189" y="0.04466" z="0.05386" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="114.6" x="0" y="1" z="0" /> <translate x="16.72" y="0.1574" z="0" /> <rotate angle="203.7" x="-0.6069" y="1" z="0.03748" /> <scale x="0.1191" y="0.07971" z="0.1179" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="173.9" x="0" y="1" z="0" /> <translate x="15.57" y="-0.6827" z="0" /> <rotate angle="99.87" x="0.005777" y="1" z="0.00778" /> <scale x="0.0741" y="0.0615" z="0.06138" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="150.8" x="0" y="1" z="0" /> <translate x="16.23" y="0.1702" z="0" /> <rotate angle="186.3" x="-0.5021" y="1" z="0.8512" /> <scale x="0.07532" y="0.05714" z="0.07575" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="183.9" x="0" y="1" z="0" /> <translate x="15.65" y="0.3962" z="0" /> <rotate angle="173.7" x="0.4622" y="1" z="-0.5742" /> <scale x="0.06225" y="0.05843" z="0.07878" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.7" x="0" y="1" z="0" /> <translate x="15.62" y="-0.1146" z="0" /> <rotate angle="282.4" x="0.3092" y="1" z="0.3523" /> <scale x="0.123" y="0.07371" z="0.09069" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="228.7" x="0" y="1" z="0" /> <translate x="16.29" y="0.3098" z="0" /> <rotate angle="346.3" x="0.04955" y="1" z="0.3404" /> <scale x="0.04754" y="0.04804" z="0.04644" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347.9" x="0" y="1" z="0" /> <translate x="16.51" y="0.04114" z="0" /> <rotate angle="132.9" x="-0.4603" y="1" z="-0.02559" /> <scale x="0.0586" y="0.04454" z="0.0494" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="256.3" x="0" y="1" z="0" /> <translate x="16.69" y="0.3146" z="0" /> <rotate angle="113.1" x="0.9484" y="1" z="-0.6333" /> <scale x="0.1421" y="0.09029" z="0.1109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="56.81" x="0" y="1" z="0" /> <translate x="15.46" y="0.6046" z="0" /> <rotate angle="69.23" x="0.5455" y="1" z="-0.2507" /> <scale x="0.08457" y="0.06678" z="0.06679" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="42.96" x="0" y="1" z="0" /> <translate x="16.71" y="-0.3222" z="0" /> <rotate angle="7.288" x="-0.2199" y="1" z="-0.2414" /> <scale x="0.07466" y="0.06668" z="0.06788" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="3.988" x="0" y="1" z="0" /> <translate x="15.64" y="0.02224" z="0" /> <rotate angle="242.8" x="0.222" y="1" z="-0.4124" /> <scale x="0.1087" y="0.06832" z="0.07205" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.07" x="0" y="1" z="0" /> <translate x="16.61" y="-0.3142" z="0" /> <rotate angle="115.9" x="-0.9272" y="1" z="-0.3493" /> <scale x="0.1023" y="0.1017" z="0.1273" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="232" x="0" y="1" z="0" /> <translate x="16.1" y="-0.1785" z="0" /> <rotate angle="324.8" x="-0.768" y="1" z="0.9728" /> <scale x="0.05246" y="0.04535" z="0.0543" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="86.54" x="0" y="1" z="0" /> <translate x="16.61" y="-0.01126" z="0" /> <rotate angle="286.7" x="0.6209" y="1" z="-0.4616" /> <scale x="0.06516" y="0.0465" z="0.04476" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.4" x="0" y="1" z="0" /> <translate x="15.86" y="0.1167" z="0" /> <rotate angle="303.2" x="0.0967" y="1" z="-0.2255" /> <scale x="0.06211" y="0.06309" z="0.08661" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="287.9" x="0" y="1" z="0" /> <translate x="15.11" y="-0.009545" z="0" /> <rotate angle="32.74" x="-0.07629" y="1" z="-0.575" /> <scale x="0.07301" y="0.04921" z="0.08215" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.771" x="0" y="1" z="0" /> <translate x="15.09" y="0.2824" z="0" /> <rotate angle="185.8" x="0.9637" y="1" z="-0.6615" /> <scale x="0.0793" y="0.05649" z="0.0885" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="183.8" x="0" y="1" z="0" /> <translate x="15.89" y="0.1817" z="0" /> <rotate angle="128.8" x="-0.329" y="1" z="0.2296" /> <scale x="0.08938" y="0.05023" z="0.09011" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.8" x="0" y="1" z="0" /> <translate x="15.47" y="0.7524" z="0" /> <rotate angle="117.9" x="-0.3431" y="1" z="0.69" /> <scale x="0.0563" y="0.06318" z="0.07465" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="121.9" x="0" y="1" z="0" /> <translate x="15.73" y="0.4415" z="0" /> <rotate angle="238.5" x="0.3296" y="1" z="-0.1073" /> <scale x="0.1156" y="0.09595" z="0.1005" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146.1" x="0" y="1" z="0" /> <translate x="15.36" y="0.09614" z="0" /> <rotate angle="79.1" x="0.9212" y="1" z="0.3646" /> <scale x="0.1063" y="0.1026" z="0.08239" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="243.3" x="0" y="1" z="0" /> <translate x="15.89" y="-0.3748" z="0" /> <rotate angle="249.8" x="-0.4826" y="1" z="0.2891" /> <scale x="0.06754" y="0.05522" z="0.0897" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.02" x="0" y="1" z="0" /> <translate x="16.13" y="0.1975" z="0" /> <rotate angle="222" x="-0.7305" y="1" z="-0.3827" /> <scale x="0.07033" y="0.04461" z="0.06758" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.3" x="0" y="1" z="0" /> <translate x="15.99" y="0.3682" z="0" /> <rotate angle="159.3" x="0.6603" y="1" z="0.1334" /> <scale x="0.1115" y="0.07913" z="0.07958" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271.1" x="0" y="1" z="0" /> <translate x="15.63" y="-0.8779" z="0" /> <rotate angle="11.95" x="0.8678" y="1" z="0.9441" /> <scale x="0.1244" y="0.07325" z="0.1216" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="262.1" x="0" y="1" z="0" /> <translate x="15.43" y="0.2946" z="0" /> <rotate angle="5.672" x="0.7805" y="1" z="-0.1199" /> <scale x="0.09363" y="0.1081" z="0.1176" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="298.9" x="0" y="1" z="0" /> <translate x="16.28" y="-0.6824" z="0" /> <rotate angle="121.2" x="-0.8678" y="1" z="-0.8557" /> <scale x="0.07221" y="0.04286" z="0.0417" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="224.7" x="0" y="1" z="0" /> <translate x="15.14" y="-0.1424" z="0" /> <rotate angle="325.9" x="0.7401" y="1" z="0.9796" /> <scale x="0.0476" y="0.03869" z="0.06808" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="158.5" x="0" y="1" z="0" /> <translate x="16.49" y="-0.1545" z="0" /> <rotate angle="333" x="0.1043" y="1" z="0.2247" /> <scale x="0.1287" y="0.07806" z="0.08527" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="310.3" x="0" y="1" z="0" /> <translate x="15.19" y="0.7847" z="0" /> <rotate angle="70.81" x="0.9127" y="1" z="-0.4377" /> <scale x="0.1007" y="0.09413" z="0.1002" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="268.1" x="0" y="1" z="0" /> <translate x="16.56" y="0.007502" z="0" /> <rotate angle="132.6" x="0.0197" y="1" z="0.002542" /> <scale x="0.06312" y="0.05196" z="0.09626" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="9.566" x="0" y="1" z="0" /> <translate x="16.41" y="0.5393" z="0" /> <rotate angle="125.1" x="0.4644" y="1" z="0.316" /> <scale x="0.1312" y="0.07952" z="0.08842" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146.2" x="0" y="1" z="0" /> <translate x="15.95" y="0.4443" z="0" /> <rotate angle="260.1" x="-0.2934" y="1" z="0.6249" /> <scale x="0.0828" y="0.07544" z="0.06752" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="33.97" x="0" y="1" z="0" /> <translate x="15.45" y="0.6458" z="0" /> <rotate angle="78.39" x="-0.1253" y="1" z="-0.9962" /> <scale x="0.09618" y="0.07298" z="0.1018" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="287.5" x="0" y="1" z="0" /> <translate x="15.41" y="0.2155" z="0" /> <rotate angle="105.1" x="0.7255" y="1" z="0.5727" /> <scale x="0.1013" y="0.06121" z="0.1098" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.1" x="0" y="1" z="0" /> <translate x="16.53" y="-0.3878" z="0" /> <rotate angle="36.26" x="-0.1761" y="1" z="0.01912" /> <scale x="0.08755" y="0.0778" z="0.06451" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="53.68" x="0" y="1" z="0" /> <translate x="15.34" y="0.2319" z="0" /> <rotate angle="171" x="0.07544" y="1" z="-0.1207" /> <scale x="0.04324" y="0.04438" z="0.04347" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="181.3" x="0" y="1" z="0" /> <translate x="16.57" y="-0.2579" z="0" /> <rotate angle="276.3" x="0.1399" y="1" z="0.07581" /> <scale x="0.05221" y="0.02821" z="0.03001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.34" x="0" y="1" z="0" /> <translate x="16.46" y="-0.1957" z="0" /> <rotate angle="172.8" x="-0.8695" y="1" z="0.2867" /> <scale x="0.06319" y="0.05202" z="0.05588" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.9" x="0" y="1" z="0" /> <translate x="15.21" y="0.5289" z="0" /> <rotate angle="313.3" x="-0.899" y="1" z="-0.5032" /> <scale x="0.1021" y="0.05736" z="0.1078" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="30.26" x="0" y="1" z="0" /> <translate x="15.4" y="0.3476" z="0" /> <rotate angle="283.9" x="0.4454" y="1" z="-0.7718" /> <scale x="0.05503" y="0.04906" z="0.05771" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="80.45" x="0" y="1" z="0" /> <translate x="14.92" y="0.2094" z="0" /> <rotate angle="358.5" x="-0.582" y="1" z="-0.9267" /> <scale x="0.05326" y="0.0612" z="0.08135" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="272.5" x="0" y="1" z="0" /> <translate x="15.72" y="0.3172" z="0" /> <rotate angle="158.7" x="-0.1258" y="1" z="0.5372" /> <scale x="0.05066" y="0.0667" z="0.06862" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="299.1" x="0" y="1" z="0" /> <translate x="15.85" y="-0.1466" z="0" /> <rotate angle="237.9" x="0.1194" y="1" z="-0.0773" /> <scale x="0.05288" y="0.0536" z="0.05293" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206.9" x="0" y="1" z="0" /> <translate x="15.39" y="-0.655" z="0" /> <rotate angle="4.782" x="0.2541" y="1" z="0.2641" /> <scale x="0.04348" y="0.04493" z="0.06073" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.5" x="0" y="1" z="0" /> <translate x="15.84" y="-0.2471" z="0" /> <rotate angle="73.65" x="0.2852" y="1" z="0.3135" /> <scale x="0.04558" y="0.04584" z="0.05888" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="236.8" x="0" y="1" z="0" /> <translate x="14.94" y="-0.2897" z="0" /> <rotate angle="103.3" x="0.5813" y="1" z="-0.3886" /> <scale x="0.08456" y="0.06106" z="0.1033" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="196.5" x="0" y="1" z="0" /> <translate x="16.52" y="0.1113" z="0" /> <rotate angle="9.056" x="0.4481" y="1" z="-0.2626" /> <scale x="0.05739" y="0.03161" z="0.06359" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="64.69" x="0" y="1" z="0" /> <translate x="15.69" y="-0.3624" z="0" /> <rotate angle="137.9" x="-0.1294" y="1" z="-0.5439" /> <scale x="0.05171" y="0.03673" z="0.06531" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="348.8" x="0" y="1" z="0" /> <translate x="15.54" y="-0.003017" z="0" /> <rotate angle="100.4" x="-0.7809" y="1" z="-0.9156" /> <scale x="0.1178" y="0.07434" z="0.1132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="161.6" x="0" y="1" z="0" /> <translate x="16.65" y="0.1097" z="0" /> <rotate angle="153.1" x="0.877" y="1" z="0.7948" /> <scale x="0.09406" y="0.07183" z="0.1099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="85.7" x="0" y="1" z="0" /> <translate x="16.02" y="0.3609" z="0" /> <rotate angle="109" x="0.1723" y="1" z="0.4207" /> <scale x="0.0558" y="0.06024" z="0.09678" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.7" x="0" y="1" z="0" /> <translate x="16.75" y="0.2294" z="0" /> <rotate angle="170.4" x="-0.9684" y="1" z="-0.6978" /> <scale x="0.07431" y="0.07834" z="0.08103" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="80.08" x="0" y="1" z="0" /> <translate x="15.06" y="0.1878" z="0" /> <rotate angle="295.6" x="-0.1663" y="1" z="-0.4962" /> <scale x="0.03932" y="0.03886" z="0.03766" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="86.75" x="0" y="1" z="0" /> <translate x="16.58" y="0.5514" z="0" /> <rotate angle="310.8" x="-0.7991" y="1" z="-0.872" /> <scale x="0.06179" y="0.03724" z="0.05164" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="249.7" x="0" y="1" z="0" /> <translate x="16.07" y="0.1674" z="0" /> <rotate angle="157.4" x="-0.4367" y="1" z="0.1714" /> <scale x="0.09091" y="0.08378" z="0.08517" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.7" x="0" y="1" z="0" /> <translate x="15.45" y="-0.09256" z="0" /> <rotate angle="183.2" x="0.007763" y="1" z="0.439" /> <scale x="0.1118" y="0.07753" z="0.08621" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.6" x="0" y="1" z="0" /> <translate x="15.72" y="-0.1155" z="0" /> <rotate angle="356.5" x="0.8865" y="1" z="-0.4856" /> <scale x="0.104" y="0.1194" z="0.1487" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="293.2" x="0" y="1" z="0" /> <translate x="16.12" y="0.3455" z="0" /> <rotate angle="310.8" x="-0.6491" y="1" z="-0.4818" /> <scale x="0.1166" y="0.08091" z="0.07349" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="221.8" x="0" y="1" z="0" /> <translate x="15.29" y="1.162" z="0" /> <rotate angle="37.62" x="-0.04872" y="1" z="0.2989" /> <scale x="0.09209" y="0.05211" z="0.0895" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="247.4" x="0" y="1" z="0" /> <translate x="14.99" y="0.3214" z="0" /> <rotate angle="266.6" x="0.3004" y="1" z="-0.1953" /> <scale x="0.0718" y="0.05638" z="0.08404" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205" x="0" y="1" z="0" /> <translate x="15.93" y="0.8284" z="0" /> <rotate angle="357.3" x="-0.06884" y="1" z="0.6782" /> <scale x="0.07226" y="0.05611" z="0.06639" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="86.64" x="0" y="1" z="0" /> <translate x="16.38" y="-0.1805" z="0" /> <rotate angle="171.1" x="-0.375" y="1" z="-0.2631" /> <scale x="0.1412" y="0.08132" z="0.1348" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="287.6" x="0" y="1" z="0" /> <translate x="16.59" y="-0.8068" z="0" /> <rotate angle="204.5" x="-0.576" y="1" z="-0.3269" /> <scale x="0.1278" y="0.07751" z="0.09205" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36.89" x="0" y="1" z="0" /> <translate x="15.21" y="-0.0512" z="0" /> <rotate angle="96.3" x="-0.2104" y="1" z="-0.9758" /> <scale x="0.1044" y="0.1093" z="0.1025" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="156.8" x="0" y="1" z="0" /> <translate x="15.66" y="-0.2437" z="0" /> <rotate angle="345.7" x="-0.5432" y="1" z="-0.494" /> <scale x="0.05006" y="0.03086" z="0.02881" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="8.745" x="0" y="1" z="0" /> <translate x="15.1" y="-0.1156" z="0" /> <rotate angle="134" x="0.9789" y="1" z="0.7734" /> <scale x="0.07236" y="0.06101" z="0.1094" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="44.86" x="0" y="1" z="0" /> <translate x="16.6" y="-0.4476" z="0" /> <rotate angle="197.9" x="0.6257" y="1" z="-0.6912" /> <scale x="0.0472" y="0.0387" z="0.04681" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.3" x="0" y="1" z="0" /> <translate x="15.43" y="-0.1838" z="0" /> <rotate angle="215.7" x="0.8438" y="1" z="0.6249" /> <scale x="0.1083" y="0.09459" z="0.1117" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="204" x="0" y="1" z="0" /> <translate x="15.55" y="0.135" z="0" /> <rotate angle="254.3" x="0.8626" y="1" z="0.2914" /> <scale x="0.114" y="0.07915" z="0.1112" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238.5" x="0" y="1" z="0" /> <translate x="16.77" y="0.06623" z="0" /> <rotate angle="223.1" x="0.6179" y="1" z="-0.5035" /> <scale x="0.09427" y="0.0593" z="0.06247" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.1" x="0" y="1" z="0" /> <translate x="16.68" y="-0.3742" z="0" /> <rotate angle="341.8" x="0.9934" y="1" z="-0.1088" /> <scale x="0.04024" y="0.04105" z="0.04637" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="285.5" x="0" y="1" z="0" /> <translate x="16.16" y="0.4326" z="0" /> <rotate angle="173.1" x="-0.1759" y="1" z="0.9087" /> <scale x="0.04153" y="0.04351" z="0.03959" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="148.9" x="0" y="1" z="0" /> <translate x="16.6" y="0.8289" z="0" /> <rotate angle="176.9" x="-0.2098" y="1" z="0.2912" /> <scale x="0.1159" y="0.07659" z="0.09728" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="181.9" x="0" y="1" z="0" /> <translate x="15.55" y="-0.9227" z="0" /> <rotate angle="19.97" x="-0.1542" y="1" z="0.673" /> <scale x="0.05249" y="0.03522" z="0.04404" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="251.2" x="0" y="1" z="0" /> <translate x="16.83" y="-0.7327" z="0" /> <rotate angle="138.1" x="-0.4767" y="1" z="0.2414" /> <scale x="0.1213" y="0.09597" z="0.0816" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="23.57" x="0" y="1" z="0" /> <translate x="15.98" y="-0.2891" z="0" /> <rotate angle="215.3" x="-0.7684" y="1" z="0.1983" /> <scale x="0.05816" y="0.06819" z="0.09016" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="313.6" x="0" y="1" z="0" /> <translate x="16.87" y="0.287" z="0" /> <rotate angle="99.56" x="0.8402" y="1" z="0.6522" /> <scale x="0.07876" y="0.103" z="0.119" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="322.2" x="0" y="1" z="0" /> <translate x="15.39" y="-0.3024" z="0" /> <rotate angle="195.5" x="0.8567" y="1" z="0.1335" /> <scale x="0.07708" y="0.05642" z="0.05991" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="328.9" x="0" y="1" z="0" /> <translate x="16.03" y="-0.1588" z="0" /> <rotate angle="261.7" x="0.9375" y="1" z="0.2466" /> <scale x="0.09277" y="0.1014" z="0.1334" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172.1" x="0" y="1" z="0" /> <translate x="16.17" y="-0.5349" z="0" /> <rotate angle="21.47" x="0.5806" y="1" z="-0.9382" /> <scale x="0.0887" y="0.09118" z="0.1535" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="233.3" x="0" y="1" z="0" /> <translate x="16.5" y="-0.1139" z="0" /> <rotate angle="190.4" x="0.2112" y="1" z="-0.349" /> <scale x="0.05705" y="0.04242" z="0.06898" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.2" x="0" y="1" z="0" /> <translate x="16.81" y="0.1572" z="0" /> <rotate angle="289.2" x="-0.65" y="1" z="0.1171" /> <scale x="0.06285" y="0.04695" z="0.0565" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="278.7" x="0" y="1" z="0" /> <translate x="16.77" y="-0.8473" z="0" /> <rotate angle="58.74" x="0.6816" y="1" z="-0.2056" /> <scale x="0.03594" y="0.03322" z="0.05259" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.2" x="0" y="1" z="0" /> <translate x="16.76" y="0.2878" z="0" /> <rotate angle="208.9" x="-0.7564" y="1" z="0.603" /> <scale x="0.04215" y="0.03897" z="0.06053" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.6" x="0" y="1" z="0" /> <translate x="15.19" y="0.1229" z="0" /> <rotate angle="291.7" x="-0.5418" y="1" z="-0.998" /> <scale x="0.1358" y="0.07818" z="0.1439" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="312.2" x="0" y="1" z="0" /> <translate x="16.55" y="0.4882" z="0" /> <rotate angle="118" x="0.6678" y="1" z="0.8419" /> <scale x="0.1184" y="0.1022" z="0.1415" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="112.9" x="0" y="1" z="0" /> <translate x="16.27" y="0.3435" z="0" /> <rotate angle="90.59" x="0.08558" y="1" z="-0.7293" /> <scale x="0.1229" y="0.08399" z="0.08792" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="309.4" x="0" y="1" z="0" /> <translate x="16.68" y="0.02622" z="0" /> <rotate angle="110.3" x="-0.8037" y="1" z="-0.4363" /> <scale x="0.07777" y="0.09167" z="0.1167" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277.8" x="0" y="1" z="0" /> <translate x="15.83" y="0.5404" z="0" /> <rotate angle="316.8" x="-0.6763" y="1" z="-0.8532" /> <scale x="0.09022" y="0.07286" z="0.1031" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271" x="0" y="1" z="0" /> <translate x="15.08" y="-0.07218" z="0" /> <rotate angle="161.9" x="-0.9378" y="1" z="-0.3187" /> <scale x="0.06832" y="0.05907" z="0.05883" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.14" x="0" y="1" z="0" /> <translate x="16.48" y="-0.127" z="0" /> <rotate angle="45.8" x="-0.2299" y="1" z="-0.4141" /> <scale x="0.1221" y="0.08475" z="0.1168" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.6" x="0" y="1" z="0" /> <translate x="16.38" y="0.06935" z="0" /> <rotate angle="136.7" x="0.8432" y="1" z="0.8788" /> <scale x="0.0797" y="0.05596" z="0.06466" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="161.9" x="0" y="1" z="0" /> <translate x="16.03" y="0.3027" z="0" /> <rotate angle="180.7" x="0.5369" y="1" z="-0.6869" /> <scale x="0.1004" y="0.08274" z="0.08962" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="155.7" x="0" y="1" z="0" /> <translate x="16.88" y="-0.3412" z="0" /> <rotate angle="229.2" x="0.4808" y="1" z="0.8465" /> <scale x="0.1427" y="0.08671" z="0.08945" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="237.6" x="0" y="1" z="0" /> <translate x="15.51" y="0.04052" z="0" /> <rotate angle="328.4" x="0.8118" y="1" z="0.8527" /> <scale x="0.07535" y="0.06721" z="0.0847" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172.1" x="0" y="1" z="0" /> <translate x="16.83" y="0.5068" z="0" /> <rotate angle="9.005" x="0.6957" y="1" z="0.639" /> <scale x="0.1194" y="0.07472" z="0.1264" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.7" x="0" y="1" z="0" /> <translate x="16.56" y="0.6044" z="0" /> <rotate angle="70.77" x="0.6001" y="1" z="0.4619" /> <scale x="0.0682" y="0.04663" z="0.05607" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="32.04" x="0" y="1" z="0" /> <translate x="16.86" y="0.06092" z="0" /> <rotate angle="228" x="-0.2689" y="1" z="-0.7851" /> <scale x="0.08087" y="0.07393" z="0.09797" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="24.78" x="0" y="1" z="0" /> <translate x="15.94" y="0.334" z="0" /> <rotate angle="126.4" x="-0.1638" y="1" z="-0.6565" /> <scale x="0.08956" y="0.09184" z="0.0877" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="338.1" x="0" y="1" z="0" /> <translate x="16.08" y="-0.3555" z="0" /> <rotate angle="352.5" x="0.1262" y="1" z="-0.586" /> <scale x="0.05558" y="0.04984" z="0.06049" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="19.33" x="0" y="1" z="0" /> <translate x="15.22" y="-0.09786" z="0" /> <rotate angle="280.9" x="-0.1167" y="1" z="0.07502" /> <scale x="0.08318" y="0.06797" z="0.05987" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.8" x="0" y="1" z="0" /> <translate x="14.98" y="0.4751" z="0" /> <rotate angle="108.7" x="-0.8661" y="1" z="0.1067" /> <scale x="0.0947" y="0.09872" z="0.1216" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="235.6" x="0" y="1" z="0" /> <translate x="15.35" y="0.2099" z="0" /> <rotate angle="225.2" x="-0.4416" y="1" z="-0.1086" /> <scale x="0.04361" y="0.02697" z="0.05019" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.86" x="0" y="1" z="0" /> <translate x="15.27" y="0.2688" z="0" /> <rotate angle="214.5" x="0.3081" y="1" z="-0.2145" /> <scale x="0.09124" y="0.05971" z="0.09567" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.2" x="0" y="1" z="0" /> <translate x="15.28" y="0.5848" z="0" /> <rotate angle="36.06" x="-0.3311" y="1" z="-0.5387" /> <scale x="0.1408" y="0.1038" z="0.1383" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.5" x="0" y="1" z="0" /> <translate x="14.93" y="-0.6629" z="0" /> <rotate angle="253.6" x="-0.4027" y="1" z="0.4462" /> <scale x="0.1249" y="0.07958" z="0.0927" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126" x="0" y="1" z="0" /> <translate x="16.42" y="0.2404" z="0" /> <rotate angle="355.1" x="-0.9801" y="1" z="0.7546" /> <scale x="0.1089" y="0.09105" z="0.0849" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="10.72" x="0" y="1" z="0" /> <translate x="15.99" y="-0.4581" z="0" /> <rotate angle="272" x="-0.02134" y="1" z="-0.9268" /> <scale x="0.05639" y="0.06245" z="0.07042" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277.6" x="0" y="1" z="0" /> <translate x="15.34" y="0.3874" z="0" /> <rotate angle="275.1" x="0.2729" y="1" z="-0.1135" /> <scale x="0.05775" y="0.05802" z="0.09066" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="263.8" x="0" y="1" z="0" /> <translate x="16.24" y="0.1182" z="0" /> <rotate angle="123.5" x="-0.8081" y="1" z="-0.303" /> <scale x="0.1067" y="0.0637" z="0.08316" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="262.6" x="0" y="1" z="0" /> <translate x="16.05" y="0.4168" z="0" /> <rotate angle="53.18" x="-0.8071" y="1" z="-0.4965" /> <scale x="0.06329" y="0.03593" z="0.06394" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="185.4" x="0" y="1" z="0" /> <translate x="15.44" y="0.6166" z="0" /> <rotate angle="91.77" x="0.8991" y="1" z="0.913" /> <scale x="0.07533" y="0.05753" z="0.06791" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.729" x="0" y="1" z="0" /> <translate x="15.56" y="-0.55" z="0" /> <rotate angle="8.598" x="0.6716" y="1" z="-0.3821" /> <scale x="0.05643" y="0.05319" z="0.08535" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.879" x="0" y="1" z="0" /> <translate x="16.7" y="-0.03378" z="0" /> <rotate angle="90.03" x="0.1567" y="1" z="-0.1076" /> <scale x="0.04648" y="0.03272" z="0.0408" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="109.8" x="0" y="1" z="0" /> <translate x="15.95" y="0.2393" z="0" /> <rotate angle="284.9" x="0.1235" y="1" z="-0.04889" /> <scale x="0.1244" y="0.08087" z="0.1372" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.6" x="0" y="1" z="0" /> <translate x="15.17" y="0.3606" z="0" /> <rotate angle="252.2" x="-0.5236" y="1" z="0.07121" /> <scale x="0.06136" y="0.04667" z="0.0352" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.3" x="0" y="1" z="0" /> <translate x="15.6" y="-0.3157" z="0" /> <rotate angle="153.1" x="0.965" y="1" z="-0.6247" /> <scale x="0.09326" y="0.05744" z="0.09129" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="256" x="0" y="1" z="0" /> <translate x="14.98" y="-0.02648" z="0" /> <rotate angle="34.67" x="0.246" y="1" z="0.722" /> <scale x="0.05431" y="0.03577" z="0.06285" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.56" x="0" y="1" z="0" /> <translate x="15.33" y="0.1732" z="0" /> <rotate angle="143.3" x="0.9151" y="1" z="-0.3123" /> <scale x="0.1069" y="0.1059" z="0.09826" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347.9" x="0" y="1" z="0" /> <translate x="16.68" y="0.1351" z="0" /> <rotate angle="269.8" x="0.2016" y="1" z="-0.8" /> <scale x="0.09608" y="0.1172" z="0.1452" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="345" x="0" y="1" z="0" /> <translate x="15.1" y="0.4184" z="0" /> <rotate angle="147.8" x="0.5015" y="1" z="-0.9133" /> <scale x="0.1253" y="0.08034" z="0.1228" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="336" x="0" y="1" z="0" /> <translate x="15.67" y="0.1297" z="0" /> <rotate angle="176.1" x="-0.8416" y="1" z="0.7184" /> <scale x="0.09962" y="0.09253" z="0.08089" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="243.8" x="0" y="1" z="0" /> <translate x="15.75" y="-0.3734" z="0" /> <rotate angle="253.5" x="0.4551" y="1" z="0.2119" /> <scale x="0.1619" y="0.1255" z="0.0957" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="5.686" x="0" y="1" z="0" /> <translate x="16.75" y="-0.4359" z="0" /> <rotate angle="97.39" x="-0.9177" y="1" z="-0.7266" /> <scale x="0.09804" y="0.06932" z="0.1421" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="358.1" x="0" y="1" z="0" /> <translate x="16.38" y="0.1772" z="0" /> <rotate angle="209.9" x="-0.7377" y="1" z="-0.1734" /> <scale x="0.0464" y="0.05648" z="0.06471" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="340.7" x="0" y="1" z="0" /> <translate x="14.91" y="-0.1048" z="0" /> <rotate angle="263.4" x="-0.9155" y="1" z="0.3908" /> <scale x="0.09899" y="0.1274" z="0.1564" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177.5" x="0" y="1" z="0" /> <translate x="15.88" y="0.05835" z="0" /> <rotate angle="315.4" x="-0.1601" y="1" z="-0.4677" /> <scale x="0.05346" y="0.04887" z="0.04133" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="86.11" x="0" y="1" z="0" /> <translate x="15.82" y="-0.273" z="0" /> <rotate angle="77.47" x="-0.9668" y="1" z="-0.343" /> <scale x="0.1209" y="0.09669" z="0.1553" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="112.7" x="0" y="1" z="0" /> <translate x="15.15" y="-0.3635" z="0" /> <rotate angle="316.4" x="0.395" y="1" z="0.4597" /> <scale x="0.05596" y="0.07518" z="0.07691" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="273.1" x="0" y="1" z="0" /> <translate x="15.5" y="-0.03112" z="0" /> <rotate angle="123.9" x="0.6485" y="1" z="0.6091" /> <scale x="0.09508" y="0.08186" z="0.07201" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="352.1" x="0" y="1" z="0" /> <translate x="15.14" y="-0.2357" z="0" /> <rotate angle="233.3" x="0.5591" y="1" z="0.0319" /> <scale x="0.04501" y="0.0524" z="0.06759" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.4" x="0" y="1" z="0" /> <translate x="16.74" y="-0.305" z="0" /> <rotate angle="46.43" x="-0.1483" y="1" z="-0.1573" /> <scale x="0.09265" y="0.08395" z="0.09704" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="155.6" x="0" y="1" z="0" /> <translate x="16.02" y="-0.4104" z="0" /> <rotate angle="349.9" x="-0.8193" y="1" z="-0.9661" /> <scale x="0.06781" y="0.05592" z="0.06696" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="259.7" x="0" y="1" z="0" /> <translate x="15.69" y="-0.4446" z="0" /> <rotate angle="338" x="-0.4282" y="1" z="-0.06955" /> <scale x="0.0616" y="0.04427" z="0.08941" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.6" x="0" y="1" z="0" /> <translate x="15.02" y="0.1479" z="0" /> <rotate angle="251.3" x="0.5935" y="1" z="-0.06069" /> <scale x="0.1446" y="0.08381" z="0.1026" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.5" x="0" y="1" z="0" /> <translate x="15.37" y="0.2086" z="0" /> <rotate angle="257.5" x="-0.08154" y="1" z="-0.7098" /> <scale x="0.0901" y="0.09817" z="0.1513" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="21.78" x="0" y="1" z="0" /> <translate x="16.36" y="-0.6667" z="0" /> <rotate angle="321" x="0.8652" y="1" z="0.2332" /> <scale x="0.05473" y="0.04" z="0.04544" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="35.89" x="0" y="1" z="0" /> <translate x="16.08" y="-0.2332" z="0" /> <rotate angle="123.3" x="0.1459" y="1" z="-0.3505" /> <scale x="0.1407" y="0.08017" z="0.1035" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="158.3" x="0" y="1" z="0" /> <translate x="16.53" y="0.1264" z="0" /> <rotate angle="342.6" x="-0.3451" y="1" z="0.2121" /> <scale x="0.0638" y="0.04127" z="0.07139" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="39.88" x="0" y="1" z="0" /> <translate x="15.72" y="-0.3567" z="0" /> <rotate angle="61.61" x="-0.3878" y="1" z="0.2368" /> <scale x="0.05102" y="0.04602" z="0.0734" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="324.3" x="0" y="1" z="0" /> <translate x="15.93" y="-0.3491" z="0" /> <rotate angle="56.17" x="-0.476" y="1" z="-0.1227" /> <scale x="0.06616" y="0.04469" z="0.07358" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="326.9" x="0" y="1" z="0" /> <translate x="15.23" y="0.06589" z="0" /> <rotate angle="145.4" x="-0.04982" y="1" z="-0.2071" /> <scale x="0.05327" y="0.0449" z="0.06846" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="278.7" x="0" y="1" z="0" /> <translate x="16.71" y="0.1739" z="0" /> <rotate angle="189.1" x="0.3639" y="1" z="-0.2373" /> <scale x="0.09808" y="0.05483" z="0.1007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="97.76" x="0" y="1" z="0" /> <translate x="15.17" y="0.2483" z="0" /> <rotate angle="63.75" x="-0.3275" y="1" z="0.363" /> <scale x="0.1005" y="0.0834" z="0.08478" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.6" x="0" y="1" z="0" /> <translate x="14.9" y="-0.218" z="0" /> <rotate angle="76.18" x="0.6457" y="1" z="0.1" /> <scale x="0.0998" y="0.06525" z="0.08899" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="117.6" x="0" y="1" z="0" /> <translate x="15.4" y="-0.07261" z="0" /> <rotate angle="318.6" x="0.3078" y="1" z="-0.773" /> <scale x="0.08358" y="0.06515" z="0.07963" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="16.02" x="0" y="1" z="0" /> <translate x="15.23" y="0.2743" z="0" /> <rotate angle="154.7" x="-0.5157" y="1" z="0.9634" /> <scale x="0.0643" y="0.05873" z="0.06648" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271.2" x="0" y="1" z="0" /> <translate x="15.58" y="0.9504" z="0" /> <rotate angle="128.3" x="0.7778" y="1" z="-0.4058" /> <scale x="0.0762" y="0.04079" z="0.06884" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36.28" x="0" y="1" z="0" /> <translate x="15.3" y="0.2825" z="0" /> <rotate angle="101.6" x="-0.4551" y="1" z="-0.8265" /> <scale x="0.1448" y="0.09644" z="0.1248" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="354.5" x="0" y="1" z="0" /> <translate x="14.99" y="-0.2471" z="0" /> <rotate angle="59.26" x="0.2589" y="1" z="0.3141" /> <scale x="0.05462" y="0.05523" z="0.04821" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="183.8" x="0" y="1" z="0" /> <translate x="15.26" y="-0.2108" z="0" /> <rotate angle="185" x="-0.04729" y="1" z="0.1072" /> <scale x="0.09097" y="0.07947" z="0.1003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="261.7" x="0" y="1" z="0" /> <translate x="16.69" y="-0.1004" z="0" /> <rotate angle="216.8" x="0.5638" y="1" z="-0.7424" /> <scale x="0.08162" y="0.08347" z="0.0902" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="106" x="0" y="1" z="0" /> <translate x="16.6" y="0.02026" z="0" /> <rotate angle="147.1" x="-0.6894" y="1" z="0.318" /> <scale x="0.07805" y="0.08922" z="0.12" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="114.9" x="0" y="1" z="0" /> <translate x="15.17" y="0.1814" z="0" /> <rotate angle="145.3" x="0.6003" y="1" z="-0.8243" /> <scale x="0.04788" y="0.04219" z="0.05303" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.7" x="0" y="1" z="0" /> <translate x="16.77" y="0.3054" z="0" /> <rotate angle="283.5" x="0.145" y="1" z="-0.7649" /> <scale x="0.1475" y="0.1067" z="0.1203" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="91.94" x="0" y="1" z="0" /> <translate x="15.09" y="0.2184" z="0" /> <rotate angle="286.4" x="0.5922" y="1" z="0.7621" /> <scale x="0.07843" y="0.0491" z="0.08614" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="114.2" x="0" y="1" z="0" /> <translate x="15.19" y="-0.218" z="0" /> <rotate angle="55.32" x="0.6638" y="1" z="-0.07873" /> <scale x="0.1211" y="0.08126" z="0.09834" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="292.3" x="0" y="1" z="0" /> <translate x="15.58" y="-0.1817" z="0" /> <rotate angle="145.3" x="0.7229" y="1" z="0.5202" /> <scale x="0.1317" y="0.0794" z="0.1195" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.9" x="0" y="1" z="0" /> <translate x="15.62" y="0.3787" z="0" /> <rotate angle="30.49" x="-0.6098" y="1" z="0.9284" /> <scale x="0.07957" y="0.05949" z="0.05708" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="14.12" x="0" y="1" z="0" /> <translate x="16.52" y="-0.4374" z="0" /> <rotate angle="331.1" x="-0.7942" y="1" z="-0.7225" /> <scale x="0.08379" y="0.07287" z="0.06677" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="242.1" x="0" y="1" z="0" /> <translate x="16.18" y="-0.08039" z="0" /> <rotate angle="3.833" x="-0.5262" y="1" z="0.5578" /> <scale x="0.1256" y="0.1095" z="0.08232" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="54.96" x="0" y="1" z="0" /> <translate x="15.96" y="0.02602" z="0" /> <rotate angle="172.4" x="-0.4443" y="1" z="0.9212" /> <scale x="0.1085" y="0.07864" z="0.08212" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="281.7" x="0" y="1" z="0" /> <translate x="16.26" y="-0.2024" z="0" /> <rotate angle="131" x="0.7631" y="1" z="0.3693" /> <scale x="0.07675" y="0.05355" z="0.07943" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.2" x="0" y="1" z="0" /> <translate x="16.02" y="0.1452" z="0" /> <rotate angle="176.2" x="0.6997" y="1" z="-0.7024" /> <scale x="0.08904" y="0.1212" z="0.1427" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="121.6" x="0" y="1" z="0" /> <translate x="16.33" y="-0.4043" z="0" /> <rotate angle="16.31" x="-0.7537" y="1" z="-0.8473" /> <scale x="0.1054" y="0.1138" z="0.1243" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.2" x="0" y="1" z="0" /> <translate x="15.54" y="-0.02659" z="0" /> <rotate angle="160" x="-0.3832" y="1" z="0.2055" /> <scale x="0.05857" y="0.04399" z="0.04869" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="124.8" x="0" y="1" z="0" /> <translate x="16.85" y="0.3804" z="0" /> <rotate angle="44.52" x="-0.3089" y="1" z="-0.7477" /> <scale x="0.1432" y="0.1173" z="0.09393" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="152.1" x="0" y="1" z="0" /> <translate x="16.87" y="0.4472" z="0" /> <rotate angle="20.34" x="0.05629" y="1" z="-0.3988" /> <scale x="0.04994" y="0.03653" z="0.05181" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="242.6" x="0" y="1" z="0" /> <translate x="16.02" y="-0.7622" z="0" /> <rotate angle="257.1" x="-0.05779" y="1" z="-0.07225" /> <scale x="0.0825" y="0.08382" z="0.1044" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="102.9" x="0" y="1" z="0" /> <translate x="14.98" y="-0.4734" z="0" /> <rotate angle="293.8" x="-0.02328" y="1" z="-0.6485" /> <scale x="0.06901" y="0.054" z="0.06879" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="97.61" x="0" y="1" z="0" /> <translate x="16.37" y="0.1027" z="0" /> <rotate angle="125.7" x="0.1953" y="1" z="-0.7754" /> <scale x="0.09862" y="0.07749" z="0.1173" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.8" x="0" y="1" z="0" /> <translate x="15.58" y="0.2626" z="0" /> <rotate angle="297.2" x="-0.8739" y="1" z="0.08583" /> <scale x="0.05436" y="0.06655" z="0.0711" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="263.9" x="0" y="1" z="0" /> <translate x="16.87" y="-0.17" z="0" /> <rotate angle="192.6" x="0.9139" y="1" z="-0.493" /> <scale x="0.09475" y="0.09313" z="0.1615" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="9.197" x="0" y="1" z="0" /> <translate x="16.79" y="-0.03884" z="0" /> <rotate angle="315.7" x="-0.4865" y="1" z="0.642" /> <scale x="0.07583" y="0.07054" z="0.09188" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="6.619" x="0" y="1" z="0" /> <translate x="15.73" y="0.4472" z="0" /> <rotate angle="85.18" x="0.4168" y="1" z="0.305" /> <scale x="0.1066" y="0.09334" z="0.1311" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="34.22" x="0" y="1" z="0" /> <translate x="16.74" y="0.4869" z="0" /> <rotate angle="287.9" x="-0.08237" y="1" z="0.5892" /> <scale x="0.05609" y="0.04504" z="0.09266" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349.1" x="0" y="1" z="0" /> <translate x="16.75" y="0.2347" z="0" /> <rotate angle="262.9" x="0.3395" y="1" z="0.6858" /> <scale x="0.07605" y="0.07099" z="0.1133" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="147.2" x="0" y="1" z="0" /> <translate x="16.02" y="0.1356" z="0" /> <rotate angle="52.67" x="0.844" y="1" z="-0.1213" /> <scale x="0.08384" y="0.09558" z="0.1226" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="66.62" x="0" y="1" z="0" /> <translate x="15.72" y="-0.1898" z="0" /> <rotate angle="256.8" x="-0.7363" y="1" z="-0.4891" /> <scale x="0.08926" y="0.05604" z="0.07043" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.7" x="0" y="1" z="0" /> <translate x="16.62" y="0.1595" z="0" /> <rotate angle="6.669" x="-0.137" y="1" z="-0.5257" /> <scale x="0.04664" y="0.03397" z="0.03718" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.7" x="0" y="1" z="0" /> <translate x="16.86" y="-0.1468" z="0" /> <rotate angle="80.26" x="-0.1216" y="1" z="0.9721" /> <scale x="0.04384" y="0.05165" z="0.04499" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.8" x="0" y="1" z="0" /> <translate x="15.53" y="-0.2058" z="0" /> <rotate angle="66.37" x="-0.7969" y="1" z="0.2544" /> <scale x="0.08536" y="0.0556" z="0.08976" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="163.1" x="0" y="1" z="0" /> <translate x="16.74" y="0.03237" z="0" /> <rotate angle="46.19" x="0.2237" y="1" z="0.5165" /> <scale x="0.05677" y="0.04293" z="0.04561" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.1" x="0" y="1" z="0" /> <translate x="15.84" y="-0.1886" z="0" /> <rotate angle="322.7" x="0.9896" y="1" z="0.1136" /> <scale x="0.06339" y="0.06134" z="0.08043" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.3" x="0" y="1" z="0" /> <translate x="15.34" y="-0.4413" z="0" /> <rotate angle="359.7" x="-0.217" y="1" z="0.8776" /> <scale x="0.1106" y="0.06763" z="0.1078" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="157.2" x="0" y="1" z="0" /> <translate x="16.2" y="0.1578" z="0" /> <rotate angle="171.5" x="0.4897" y="1" z="0.2611" /> <scale x="0.09175" y="0.04451" z="0.06283" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="334.7" x="0" y="1" z="0" /> <translate x="16.24" y="-0.1755" z="0" /> <rotate angle="9.731" x="0.05196" y="1" z="0.2652" /> <scale x="0.02981" y="0.02467" z="0.03849" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.82" x="0" y="1" z="0" /> <translate x="16.61" y="-0.7602" z="0" /> <rotate angle="280.7" x="-0.992" y="1" z="-0.5008" /> <scale x="0.0774" y="0.05897" z="0.06194" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="115.5" x="0" y="1" z="0" /> <translate x="16.66" y="0.4586" z="0" /> <rotate angle="291.2" x="-0.7819" y="1" z="0.5586" /> <scale x="0.0614" y="0.06121" z="0.09064" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="140.6" x="0" y="1" z="0" /> <translate x="15.95" y="-0.3308" z="0" /> <rotate angle="252.1" x="-0.7169" y="1" z="-0.9295" /> <scale x="0.1616" y="0.1249" z="0.1474" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="299.1" x="0" y="1" z="0" /> <translate x="16.25" y="0.1788" z="0" /> <rotate angle="191.5" x="-0.9604" y="1" z="-0.319" /> <scale x="0.08589" y="0.06839" z="0.1212" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="125.6" x="0" y="1" z="0" /> <translate x="15.03" y="0.7488" z="0" /> <rotate angle="261.3" x="0.6188" y="1" z="0.5787" /> <scale x="0.07962" y="0.08692" z="0.08692" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="285" x="0" y="1" z="0" /> <translate x="15.14" y="-0.1039" z="0" /> <rotate angle="185.8" x="-0.5308" y="1" z="0.7139" /> <scale x="0.03114" y="0.03861" z="0.04934" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.33" x="0" y="1" z="0" /> <translate x="15.55" y="0.9981" z="0" /> <rotate angle="355.3" x="0.549" y="1" z="0.8542" /> <scale x="0.08993" y="0.07121" z="0.08111" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="346.8" x="0" y="1" z="0" /> <translate x="15.06" y="0.01193" z="0" /> <rotate angle="355.9" x="-0.8794" y="1" z="-0.1302" /> <scale x="0.08989" y="0.0785" z="0.09733" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="46.11" x="0" y="1" z="0" /> <translate x="16.89" y="-0.5444" z="0" /> <rotate angle="268" x="0.4053" y="1" z="0.7754" /> <scale x="0.1007" y="0.06377" z="0.0823" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="111.3" x="0" y="1" z="0" /> <translate x="16.6" y="0.01326" z="0" /> <rotate angle="27.66" x="-0.8058" y="1" z="-0.3773" /> <scale x="0.111" y="0.08117" z="0.1106" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="44.39" x="0" y="1" z="0" /> <translate x="15" y="-0.1174" z="0" /> <rotate angle="222.9" x="-0.5451" y="1" z="0.1292" /> <scale x="0.07858" y="0.08481" z="0.1141" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="142.1" x="0" y="1" z="0" /> <translate x="15.44" y="-0.5552" z="0" /> <rotate angle="61.94" x="-0.4716" y="1" z="0.01866" /> <scale x="0.06505" y="0.04552" z="0.06723" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="21.28" x="0" y="1" z="0" /> <translate x="15.5" y="-0.3887" z="0" /> <rotate angle="282.7" x="-0.2672" y="1" z="-0.9988" /> <scale x="0.1275" y="0.1042" z="0.1281" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353" x="0" y="1" z="0" /> <translate x="16.48" y="-0.1" z="0" /> <rotate angle="47.18" x="-0.9601" y="1" z="-0.0117" /> <scale x="0.03943" y="0.03541" z="0.05628" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="2.202" x="0" y="1" z="0" /> <translate x="15.42" y="-0.1751" z="0" /> <rotate angle="149.2" x="-0.2803" y="1" z="-0.3519" /> <scale x="0.03443" y="0.02806" z="0.03598" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="6.896" x="0" y="1" z="0" /> <translate x="16.57" y="0.16" z="0" /> <rotate angle="324.2" x="-0.08554" y="1" z="-0.5893" /> <scale x="0.106" y="0.06399" z="0.08941" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="295.2" x="0" y="1" z="0" /> <translate x="16.68" y="0.297" z="0" /> <rotate angle="242.5" x="0.2569" y="1" z="0.2405" /> <scale x="0.06973" y="0.06587" z="0.09693" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="136.1" x="0" y="1" z="0" /> <translate x="15.04" y="0.2866" z="0" /> <rotate angle="27.36" x="0.5387" y="1" z="-0.6563" /> <scale x="0.04985" y="0.03921" z="0.05153" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="124.7" x="0" y="1" z="0" /> <translate x="15.3" y="0.4124" z="0" /> <rotate angle="206.7" x="0.3467" y="1" z="-0.5327" /> <scale x="0.1068" y="0.112" z="0.09839" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="137.4" x="0" y="1" z="0" /> <translate x="15.1" y="-0.4987" z="0" /> <rotate angle="230.5" x="0.2743" y="1" z="0.04936" /> <scale x="0.09054" y="0.07309" z="0.09682" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="307.3" x="0" y="1" z="0" /> <translate x="16.4" y="0.1083" z="0" /> <rotate angle="126.1" x="0.7729" y="1" z="0.3123" /> <scale x="0.04669" y="0.03639" z="0.04122" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="31.58" x="0" y="1" z="0" /> <translate x="15.34" y="0.4192" z="0" /> <rotate angle="203.7" x="0.2024" y="1" z="-0.8393" /> <scale x="0.09491" y="0.05694" z="0.07053" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="278.2" x="0" y="1" z="0" /> <translate x="15.38" y="-0.364" z="0" /> <rotate angle="194.5" x="0.6793" y="1" z="0.9753" /> <scale x="0.08951" y="0.05354" z="0.06735" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277" x="0" y="1" z="0" /> <translate x="15.98" y="-0.2286" z="0" /> <rotate angle="273.6" x="-0.5671" y="1" z="0.137" /> <scale x="0.1132" y="0.1028" z="0.134" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="158.2" x="0" y="1" z="0" /> <translate x="15.36" y="0.04859" z="0" /> <rotate angle="260.9" x="0.9793" y="1" z="0.9978" /> <scale x="0.1032" y="0.08006" z="0.1168" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288" x="0" y="1" z="0" /> <translate x="15.43" y="-0.2426" z="0" /> <rotate angle="128.7" x="-0.9482" y="1" z="-0.05971" /> <scale x="0.09996" y="0.09784" z="0.09704" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.7" x="0" y="1" z="0" /> <translate x="15.52" y="0.3178" z="0" /> <rotate angle="180" x="0.06023" y="1" z="-0.223" /> <scale x="0.03722" y="0.03604" z="0.04213" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="48.08" x="0" y="1" z="0" /> <translate x="14.94" y="0.2472" z="0" /> <rotate angle="115" x="0.485" y="1" z="-0.01356" /> <scale x="0.1158" y="0.06437" z="0.08231" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="286.5" x="0" y="1" z="0" /> <translate x="14.91" y="0.1599" z="0" /> <rotate angle="158.1" x="0.1512" y="1" z="0.9269" /> <scale x="0.06878" y="0.0552" z="0.09365" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="231.1" x="0" y="1" z="0" /> <translate x="16.09" y="0.1761" z="0" /> <rotate angle="192.4" x="0.1642" y="1" z="-0.8667" /> <scale x="0.1032" y="0.07037" z="0.146" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="268.2" x="0" y="1" z="0" /> <translate x="15.65" y="-0.1781" z="0" /> <rotate angle="80.15" x="-0.4581" y="1" z="-0.02613" /> <scale x="0.113" y="0.0871" z="0.1516" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353.1" x="0" y="1" z="0" /> <translate x="15.13" y="-0.2236" z="0" /> <rotate angle="281.9" x="0.4254" y="1" z="0.5863" /> <scale x="0.06939" y="0.03713" z="0.05591" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="42.21" x="0" y="1" z="0" /> <translate x="16.68" y="-0.3999" z="0" /> <rotate angle="54.24" x="-0.007065" y="1" z="-0.9004" /> <scale x="0.1018" y="0.06523" z="0.07047" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="59.05" x="0" y="1" z="0" /> <translate x="16.65" y="0.5024" z="0" /> <rotate angle="168.7" x="-0.7844" y="1" z="-0.4731" /> <scale x="0.1116" y="0.06052" z="0.09056" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="331.9" x="0" y="1" z="0" /> <translate x="16.35" y="-0.4792" z="0" /> <rotate angle="313.9" x="-0.6706" y="1" z="-0.5197" /> <scale x="0.1495" y="0.09843" z="0.08578" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.33" x="0" y="1" z="0" /> <translate x="15.92" y="-0.02703" z="0" /> <rotate angle="258.5" x="0.075" y="1" z="-0.3821" /> <scale x="0.09022" y="0.07284" z="0.07252" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.1" x="0" y="1" z="0" /> <translate x="16.78" y="0.8955" z="0" /> <rotate angle="267.8" x="0.81" y="1" z="-0.7228" /> <scale x="0.04312" y="0.03604" z="0.03946" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.2" x="0" y="1" z="0" /> <translate x="16.83" y="-0.4749" z="0" /> <rotate angle="186.3" x="0.5714" y="1" z="-0.6279" /> <scale x="0.1164" y="0.07702" z="0.1168" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="100.6" x="0" y="1" z="0" /> <translate x="16.87" y="0.4797" z="0" /> <rotate angle="80.41" x="0.7549" y="1" z="-0.5449" /> <scale x="0.05585" y="0.03735" z="0.06094" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.16" x="0" y="1" z="0" /> <translate x="15.07" y="0.0354" z="0" /> <rotate angle="258" x="-0.9315" y="1" z="0.03167" /> <scale x="0.04372" y="0.04633" z="0.04277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.2" x="0" y="1" z="0" /> <translate x="15.1" y="-0.3335" z="0" /> <rotate angle="38.21" x="-0.8952" y="1" z="-0.4732" /> <scale x="0.08324" y="0.06089" z="0.05364" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="229.2" x="0" y="1" z="0" /> <translate x="16.84" y="-0.183" z="0" /> <rotate angle="274.4" x="-0.0546" y="1" z="0.9914" /> <scale x="0.155" y="0.08264" z="0.1495" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="215.6" x="0" y="1" z="0" /> <translate x="15.14" y="0.03922" z="0" /> <rotate angle="3.526" x="0.9454" y="1" z="-0.4757" /> <scale x="0.102" y="0.08954" z="0.06704" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.12" x="0" y="1" z="0" /> <translate x="16.63" y="0.1802" z="0" /> <rotate angle="219.1" x="-0.9882" y="1" z="0.2132" /> <scale x="0.05881" y="0.04796" z="0.05189" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="221" x="0" y="1" z="0" /> <translate x="16.44" y="-0.1711" z="0" /> <rotate angle="90.31" x="0.5927" y="1" z="0.09298" /> <scale x="0.06555" y="0.03793" z="0.04587" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="128.5" x="0" y="1" z="0" /> <translate x="16.83" y="-0.01859" z="0" /> <rotate angle="132.7" x="-0.1309" y="1" z="0.1548" /> <scale x="0.07782" y="0.07625" z="0.112" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="355.4" x="0" y="1" z="0" /> <translate x="16.18" y="0.1938" z="0" /> <rotate angle="182.7" x="-0.3718" y="1" z="0.1981" /> <scale x="0.06782" y="0.06101" z="0.04908" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="295.4" x="0" y="1" z="0" /> <translate x="15.83" y="0.4198" z="0" /> <rotate angle="191.7" x="-0.5533" y="1" z="0.5302" /> <scale x="0.08442" y="0.06791" z="0.09726" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.8" x="0" y="1" z="0" /> <translate x="15.61" y="-0.01524" z="0" /> <rotate angle="227.4" x="-0.9505" y="1" z="0.7126" /> <scale x="0.153" y="0.08473" z="0.09001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.5" x="0" y="1" z="0" /> <translate x="15.57" y="0.6663" z="0" /> <rotate angle="283.3" x="0.3614" y="1" z="0.1707" /> <scale x="0.08848" y="0.05295" z="0.07327" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="37.16" x="0" y="1" z="0" /> <translate x="15.33" y="-0.003639" z="0" /> <rotate angle="330.6" x="-0.06225" y="1" z="0.0351" /> <scale x="0.1019" y="0.09464" z="0.1008" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.3" x="0" y="1" z="0" /> <translate x="15.83" y="0.08842" z="0" /> <rotate angle="71.2" x="0.2471" y="1" z="0.01844" /> <scale x="0.1234" y="0.07469" z="0.1134" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="171.2" x="0" y="1" z="0" /> <translate x="16.75" y="0.01168" z="0" /> <rotate angle="180.1" x="-0.9284" y="1" z="-0.09661" /> <scale x="0.04791" y="0.03586" z="0.04667" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.8" x="0" y="1" z="0" /> <translate x="16.1" y="-0.1491" z="0" /> <rotate angle="59.23" x="0.4133" y="1" z="0.8495" /> <scale x="0.03407" y="0.0423" z="0.04516" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="311.4" x="0" y="1" z="0" /> <translate x="16.19" y="0.05271" z="0" /> <rotate angle="311.6" x="0.4092" y="1" z="-0.9851" /> <scale x="0.09693" y="0.06019" z="0.06425" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.9" x="0" y="1" z="0" /> <translate x="16.01" y="-0.1403" z="0" /> <rotate angle="207.3" x="-0.6366" y="1" z="-0.3361" /> <scale x="0.1347" y="0.1196" z="0.09604" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="53.73" x="0" y="1" z="0" /> <translate x="15.83" y="0.4903" z="0" /> <rotate angle="312.8" x="0.08585" y="1" z="0.8724" /> <scale x="0.122" y="0.08907" z="0.07317" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177.1" x="0" y="1" z="0" /> <translate x="15.06" y="0.1465" z="0" /> <rotate angle="324.8" x="-0.01488" y="1" z="-0.3471" /> <scale x="0.0831" y="0.1027" z="0.1058" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238.4" x="0" y="1" z="0" /> <translate x="16.32" y="-0.2722" z="0" /> <rotate angle="174.2" x="0.316" y="1" z="-0.8667" /> <scale x="0.08786" y="0.05381" z="0.06186" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="97.73" x="0" y="1" z="0" /> <translate x="16.84" y="0.06972" z="0" /> <rotate angle="175" x="0.739" y="1" z="0.5543" /> <scale x="0.07449" y="0.04625" z="0.04813" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.3" x="0" y="1" z="0" /> <translate x="16.31" y="-0.2912" z="0" /> <rotate angle="46.4" x="-0.3802" y="1" z="0.7032" /> <scale x="0.1011" y="0.0672" z="0.1115" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="204.6" x="0" y="1" z="0" /> <translate x="15.92" y="-0.2766" z="0" /> <rotate angle="8.024" x="-0.2969" y="1" z="-0.9211" /> <scale x="0.1034" y="0.0783" z="0.1072" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="358.5" x="0" y="1" z="0" /> <translate x="16.72" y="-0.1167" z="0" /> <rotate angle="217.8" x="0.4829" y="1" z="-0.4652" /> <scale x="0.1017" y="0.1078" z="0.1276" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.3" x="0" y="1" z="0" /> <translate x="15.98" y="-0.169" z="0" /> <rotate angle="130.2" x="-0.846" y="1" z="0.7512" /> <scale x="0.1302" y="0.07589" z="0.1023" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.8" x="0" y="1" z="0" /> <translate x="15.88" y="-0.6914" z="0" /> <rotate angle="179" x="-0.4825" y="1" z="-0.554" /> <scale x="0.04234" y="0.04048" z="0.04725" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241.3" x="0" y="1" z="0" /> <translate x="15.58" y="-0.2023" z="0" /> <rotate angle="185.2" x="-0.7913" y="1" z="-0.2815" /> <scale x="0.1544" y="0.1229" z="0.1077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="26.83" x="0" y="1" z="0" /> <translate x="15.9" y="0.5719" z="0" /> <rotate angle="304.2" x="0.7119" y="1" z="-0.8623" /> <scale x="0.06298" y="0.07075" z="0.05322" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="342.4" x="0" y="1" z="0" /> <translate x="16.19" y="-0.1585" z="0" /> <rotate angle="312.4" x="0.7904" y="1" z="-0.3468" /> <scale x="0.07164" y="0.06326" z="0.07622" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="3.134" x="0" y="1" z="0" /> <translate x="16.46" y="-0.3062" z="0" /> <rotate angle="170.2" x="0.9466" y="1" z="-0.6099" /> <scale x="0.0348" y="0.04479" z="0.04287" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="228.6" x="0" y="1" z="0" /> <translate x="15.02" y="-0.4087" z="0" /> <rotate angle="348.7" x="0.6521" y="1" z="0.5812" /> <scale x="0.1035" y="0.06" z="0.1046" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="341" x="0" y="1" z="0" /> <translate x="16.33" y="-0.6239" z="0" /> <rotate angle="121.8" x="-0.3491" y="1" z="0.7177" /> <scale x="0.1213" y="0.09766" z="0.09085" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="281.3" x="0" y="1" z="0" /> <translate x="15.48" y="-0.1921" z="0" /> <rotate angle="27.8" x="0.9" y="1" z="-0.2826" /> <scale x="0.09521" y="0.08086" z="0.1161" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.8" x="0" y="1" z="0" /> <translate x="16.61" y="-0.4833" z="0" /> <rotate angle="189.2" x="-0.04288" y="1" z="-0.7178" /> <scale x="0.07769" y="0.07823" z="0.06896" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="52.67" x="0" y="1" z="0" /> <translate x="15.91" y="-0.1014" z="0" /> <rotate angle="49.5" x="0.7686" y="1" z="-0.9096" /> <scale x="0.1073" y="0.06977" z="0.1411" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="233.9" x="0" y="1" z="0" /> <translate x="15.19" y="-0.02378" z="0" /> <rotate angle="187.5" x="-0.4386" y="1" z="0.9062" /> <scale x="0.1038" y="0.08286" z="0.1017" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="68.54" x="0" y="1" z="0" /> <translate x="15.16" y="0.3654" z="0" /> <rotate angle="243.6" x="-0.2713" y="1" z="0.8545" /> <scale x="0.0814" y="0.07941" z="0.06468" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="108" x="0" y="1" z="0" /> <translate x="15.77" y="-0.1777" z="0" /> <rotate angle="104.9" x="-0.08685" y="1" z="0.1141" /> <scale x="0.07193" y="0.04992" z="0.07344" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="258.7" x="0" y="1" z="0" /> <translate x="16.2" y="0.3939" z="0" /> <rotate angle="66.18" x="-0.6332" y="1" z="0.324" /> <scale x="0.05908" y="0.0507" z="0.06195" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="122.7" x="0" y="1" z="0" /> <translate x="16.72" y="0.02645" z="0" /> <rotate angle="90.47" x="0.6207" y="1" z="0.3513" /> <scale x="0.04442" y="0.04928" z="0.05912" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="154.3" x="0" y="1" z="0" /> <translate x="16.12" y="0.2615" z="0" /> <rotate angle="340.6" x="-0.2531" y="1" z="0.2778" /> <scale x="0.09558" y="0.06309" z="0.09104" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="31.81" x="0" y="1" z="0" /> <translate x="16.45" y="0.2225" z="0" /> <rotate angle="46.29" x="0.3741" y="1" z="0.01871" /> <scale x="0.07405" y="0.05151" z="0.06069" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="344.2" x="0" y="1" z="0" /> <translate x="16.82" y="-0.2548" z="0" /> <rotate angle="46.66" x="0.9518" y="1" z="0.7476" /> <scale x="0.1503" y="0.111" z="0.08482" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="221.7" x="0" y="1" z="0" /> <translate x="16.14" y="-0.339" z="0" /> <rotate angle="313.3" x="0.1494" y="1" z="0.7523" /> <scale x="0.05465" y="0.03771" z="0.04107" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="105.8" x="0" y="1" z="0" /> <translate x="16.05" y="0.1434" z="0" /> <rotate angle="199.8" x="-0.3487" y="1" z="-0.84" /> <scale x="0.0778" y="0.04438" z="0.07067" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175.2" x="0" y="1" z="0" /> <translate x="15.95" y="0.09786" z="0" /> <rotate angle="228.2" x="-0.9358" y="1" z="-0.8357" /> <scale x="0.05007" y="0.05221" z="0.04758" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="255" x="0" y="1" z="0" /> <translate x="15.89" y="-0.2146" z="0" /> <rotate angle="200.5" x="-0.1594" y="1" z="0.01077" /> <scale x="0.04933" y="0.04895" z="0.04687" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.6" x="0" y="1" z="0" /> <translate x="16.67" y="-0.2836" z="0" /> <rotate angle="136.2" x="0.2063" y="1" z="0.105" /> <scale x="0.05328" y="0.06386" z="0.07902" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.08" x="0" y="1" z="0" /> <translate x="14.97" y="-0.155" z="0" /> <rotate angle="7.862" x="-0.6717" y="1" z="0.3072" /> <scale x="0.08469" y="0.08771" z="0.07542" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="220.6" x="0" y="1" z="0" /> <translate x="16.88" y="-0.2277" z="0" /> <rotate angle="15.12" x="0.6703" y="1" z="-0.04814" /> <scale x="0.0525" y="0.03276" z="0.05003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.04" x="0" y="1" z="0" /> <translate x="15.71" y="-0.3593" z="0" /> <rotate angle="62.53" x="0.3797" y="1" z="0.2351" /> <scale x="0.04903" y="0.03215" z="0.05242" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="256.2" x="0" y="1" z="0" /> <translate x="16.8" y="-0.1492" z="0" /> <rotate angle="216" x="-0.4769" y="1" z="0.8158" /> <scale x="0.09366" y="0.07046" z="0.08774" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="348.8" x="0" y="1" z="0" /> <translate x="16.8" y="0.5091" z="0" /> <rotate angle="288.8" x="-0.09097" y="1" z="-0.2096" /> <scale x="0.08404" y="0.06139" z="0.0848" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="286.4" x="0" y="1" z="0" /> <translate x="16.21" y="-0.6901" z="0" /> <rotate angle="303.2" x="-0.8237" y="1" z="0.7643" /> <scale x="0.03035" y="0.03369" z="0.03251" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="81.01" x="0" y="1" z="0" /> <translate x="15.17" y="-0.1753" z="0" /> <rotate angle="199.1" x="0.8972" y="1" z="0.01512" /> <scale x="0.1193" y="0.0824" z="0.1141" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.3" x="0" y="1" z="0" /> <translate x="15.82" y="-0.4555" z="0" /> <rotate angle="195.5" x="-0.2931" y="1" z="-0.8047" /> <scale x="0.05581" y="0.04861" z="0.05788" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="33.24" x="0" y="1" z="0" /> <translate x="15.98" y="0.2819" z="0" /> <rotate angle="290.6" x="-0.0401" y="1" z="0.7166" /> <scale x="0.1454" y="0.08027" z="0.137" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="67.22" x="0" y="1" z="0" /> <translate x="15.57" y="-0.5615" z="0" /> <rotate angle="151.1" x="-0.5528" y="1" z="-0.03396" /> <scale x="0.07085" y="0.07611" z="0.07518" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="254.2" x="0" y="1" z="0" /> <translate x="15.62" y="-0.05023" z="0" /> <rotate angle="103.7" x="0.09154" y="1" z="0.9177" /> <scale x="0.0992" y="0.06023" z="0.1272" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="74.41" x="0" y="1" z="0" /> <translate x="15.03" y="0.05577" z="0" /> <rotate angle="184" x="-0.6513" y="1" z="-0.3872" /> <scale x="0.1178" y="0.07192" z="0.1006" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="325.7" x="0" y="1" z="0" /> <translate x="15.79" y="0.1938" z="0" /> <rotate angle="233.2" x="-0.8226" y="1" z="0.09706" /> <scale x="0.06456" y="0.03934" z="0.06172" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="111.4" x="0" y="1" z="0" /> <translate x="16.39" y="-0.5728" z="0" /> <rotate angle="291.7" x="-0.8749" y="1" z="-0.1662" /> <scale x="0.07665" y="0.06381" z="0.1062" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.8" x="0" y="1" z="0" /> <translate x="15.83" y="-0.5103" z="0" /> <rotate angle="99.96" x="0.2374" y="1" z="-0.2497" /> <scale x="0.1228" y="0.1064" z="0.1374" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.7" x="0" y="1" z="0" /> <translate x="15.96" y="-0.1058" z="0" /> <rotate angle="354.7" x="-0.2665" y="1" z="0.9041" /> <scale x="0.09197" y="0.08373" z="0.1396" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="13.48" x="0" y="1" z="0" /> <translate x="16.81" y="-0.1843" z="0" /> <rotate angle="270.8" x="-0.986" y="1" z="-0.7521" /> <scale x="0.04188" y="0.05256" z="0.04629" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="128.7" x="0" y="1" z="0" /> <translate x="15.07" y="-0.3173" z="0" /> <rotate angle="61.62" x="0.8347" y="1" z="0.7896" /> <scale x="0.106" y="0.105" z="0.1284" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="203.4" x="0" y="1" z="0" /> <translate x="15.95" y="0.05818" z="0" /> <rotate angle="221.1" x="-0.3511" y="1" z="0.5353" /> <scale x="0.04935" y="0.03804" z="0.04521" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206.4" x="0" y="1" z="0" /> <translate x="16.55" y="0.5785" z="0" /> <rotate angle="146.2" x="0.443" y="1" z="0.1684" /> <scale x="0.09249" y="0.05959" z="0.09577" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="50.45" x="0" y="1" z="0" /> <translate x="15.5" y="0.3542" z="0" /> <rotate angle="257.3" x="-0.3421" y="1" z="-0.04605" /> <scale x="0.07641" y="0.09182" z="0.1106" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="171.7" x="0" y="1" z="0" /> <translate x="16.4" y="0.375" z="0" /> <rotate angle="83.38" x="0.7896" y="1" z="-0.2729" /> <scale x="0.06676" y="0.04459" z="0.05219" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="316.9" x="0" y="1" z="0" /> <translate x="16.37" y="0.185" z="0" /> <rotate angle="227.1" x="-0.7749" y="1" z="0.03782" /> <scale x="0.06628" y="0.03874" z="0.08087" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178.2" x="0" y="1" z="0" /> <translate x="16.24" y="-0.1879" z="0" /> <rotate angle="109.6" x="0.4228" y="1" z="0.7204" /> <scale x="0.07141" y="0.08907" z="0.1182" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="317.5" x="0" y="1" z="0" /> <translate x="15.04" y="0.7443" z="0" /> <rotate angle="167.6" x="0.8038" y="1" z="0.6066" /> <scale x="0.0979" y="0.1062" z="0.1282" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="358" x="0" y="1" z="0" /> <translate x="16.82" y="-0.511" z="0" /> <rotate angle="77.67" x="-0.4779" y="1" z="0.6892" /> <scale x="0.09434" y="0.08023" z="0.1008" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="304.6" x="0" y="1" z="0" /> <translate x="16.29" y="-0.2533" z="0" /> <rotate angle="2.639" x="-0.1127" y="1" z="0.9394" /> <scale x="0.1026" y="0.08456" z="0.1122" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="74.05" x="0" y="1" z="0" /> <translate x="15.83" y="0.2373" z="0" /> <rotate angle="312.5" x="-0.4858" y="1" z="0.8631" /> <scale x="0.08216" y="0.105" z="0.1346" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="133.8" x="0" y="1" z="0" /> <translate x="15.8" y="0.1257" z="0" /> <rotate angle="1.714" x="-0.4708" y="1" z="-0.7886" /> <scale x="0.1289" y="0.1095" z="0.09621" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="296.6" x="0" y="1" z="0" /> <translate x="15.4" y="0.5085" z="0" /> <rotate angle="27.33" x="0.6656" y="1" z="0.5745" /> <scale x="0.0645" y="0.04164" z="0.05819" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209.1" x="0" y="1" z="0" /> <translate x="16.28" y="-0.1388" z="0" /> <rotate angle="202.7" x="-0.7306" y="1" z="-0.5185" /> <scale x="0.05482" y="0.05154" z="0.08075" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="171" x="0" y="1" z="0" /> <translate x="14.93" y="0.3676" z="0" /> <rotate angle="286.1" x="-0.3691" y="1" z="0.08407" /> <scale x="0.06419" y="0.03391" z="0.05983" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="357.1" x="0" y="1" z="0" /> <translate x="16.13" y="0.1062" z="0" /> <rotate angle="111.6" x="-0.157" y="1" z="-0.3687" /> <scale x="0.09621" y="0.05268" z="0.09529" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="234.7" x="0" y="1" z="0" /> <translate x="16.66" y="-0.0828" z="0" /> <rotate angle="38.62" x="0.1962" y="1" z="0.5717" /> <scale x="0.1464" y="0.1036" z="0.1562" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.6" x="0" y="1" z="0" /> <translate x="16.25" y="-0.2058" z="0" /> <rotate angle="142.9" x="-0.08827" y="1" z="0.07582" /> <scale x="0.04504" y="0.03229" z="0.04859" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.8" x="0" y="1" z="0" /> <translate x="16.68" y="-0.05629" z="0" /> <rotate angle="45.32" x="-0.2795" y="1" z="0.8084" /> <scale x="0.04344" y="0.05319" z="0.07085" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="311" x="0" y="1" z="0" /> <translate x="16.86" y="0.2749" z="0" /> <rotate angle="180.9" x="-0.9694" y="1" z="-0.4927" /> <scale x="0.1141" y="0.08104" z="0.1099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.3" x="0" y="1" z="0" /> <translate x="16.26" y="0.1012" z="0" /> <rotate angle="287.9" x="0.7583" y="1" z="-0.9146" /> <scale x="0.05261" y="0.04524" z="0.05312" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="289.6" x="0" y="1" z="0" /> <translate x="16.59" y="0.1482" z="0" /> <rotate angle="16.76" x="0.9094" y="1" z="-0.5574" /> <scale x="0.08674" y="0.09149" z="0.07382" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="329.5" x="0" y="1" z="0" /> <translate x="16.41" y="0.1492" z="0" /> <rotate angle="83.32" x="-0.04685" y="1" z="-0.5761" /> <scale x="0.07732" y="0.08506" z="0.1083" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="313.7" x="0" y="1" z="0" /> <translate x="16.16" y="0.04522" z="0" /> <rotate angle="280.6" x="0.02994" y="1" z="0.181" /> <scale x="0.1096" y="0.06381" z="0.1259" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177.2" x="0" y="1" z="0" /> <translate x="16.41" y="-0.2762" z="0" /> <rotate angle="313.4" x="0.4388" y="1" z="-0.5817" /> <scale x="0.07161" y="0.05205" z="0.08754" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="183" x="0" y="1" z="0" /> <translate x="16.07" y="-0.0583" z="0" /> <rotate angle="317.2" x="0.03135" y="1" z="0.5683" /> <scale x="0.08994" y="0.07406" z="0.1026" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.8" x="0" y="1" z="0" /> <translate x="15.14" y="-0.01728" z="0" /> <rotate angle="264.3" x="-0.2576" y="1" z="0.4" /> <scale x="0.07149" y="0.05159" z="0.09334" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.9" x="0" y="1" z="0" /> <translate x="15.22" y="0.3031" z="0" /> <rotate angle="289.3" x="-0.36" y="1" z="-0.7113" /> <scale x="0.1232" y="0.07248" z="0.1185" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.3" x="0" y="1" z="0" /> <translate x="15.73" y="-0.2302" z="0" /> <rotate angle="63.29" x="-0.2615" y="1" z="-0.9862" /> <scale x="0.1305" y="0.102" z="0.1224" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.22" x="0" y="1" z="0" /> <translate x="15.58" y="0.3158" z="0" /> <rotate angle="148" x="-0.5061" y="1" z="0.3717" /> <scale x="0.05515" y="0.03652" z="0.06109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.1" x="0" y="1" z="0" /> <translate x="14.95" y="0.309" z="0" /> <rotate angle="52.69" x="0.9332" y="1" z="0.3066" /> <scale x="0.1043" y="0.08399" z="0.1331" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.4" x="0" y="1" z="0" /> <translate x="15" y="-0.4982" z="0" /> <rotate angle="213" x="-0.8444" y="1" z="0.9425" /> <scale x="0.06248" y="0.06499" z="0.05154" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="269" x="0" y="1" z="0" /> <translate x="16.52" y="-0.001067" z="0" /> <rotate angle="67.81" x="-0.6518" y="1" z="0.8402" /> <scale x="0.04465" y="0.05064" z="0.0462" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="284.3" x="0" y="1" z="0" /> <translate x="15.47" y="-0.2203" z="0" /> <rotate angle="290" x="-0.8028" y="1" z="0.5777" /> <scale x="0.1013" y="0.08359" z="0.1183" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.9" x="0" y="1" z="0" /> <translate x="16.5" y="-0.05312" z="0" /> <rotate angle="71.57" x="-0.4414" y="1" z="-0.5769" /> <scale x="0.05546" y="0.03926" z="0.05665" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="306.3" x="0" y="1" z="0" /> <translate x="16.31" y="0.08788" z="0" /> <rotate angle="92.58" x="0.5292" y="1" z="0.4374" /> <scale x="0.06124" y="0.0332" z="0.05285" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.2" x="0" y="1" z="0" /> <translate x="15.29" y="0.4823" z="0" /> <rotate angle="130.1" x="0.03808" y="1" z="0.302" /> <scale x="0.07233" y="0.09589" z="0.127" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="333.3" x="0" y="1" z="0" /> <translate x="16.2" y="0.1332" z="0" /> <rotate angle="197" x="-0.1722" y="1" z="-0.3297" /> <scale x="0.1003" y="0.06878" z="0.06219" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="141.9" x="0" y="1" z="0" /> <translate x="15.34" y="-0.2201" z="0" /> <rotate angle="185.7" x="0.4889" y="1" z="0.5622" /> <scale x="0.1166" y="0.1123" z="0.0928" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.4" x="0" y="1" z="0" /> <translate x="15.24" y="0.537" z="0" /> <rotate angle="40.71" x="0.1408" y="1" z="-0.1906" /> <scale x="0.1348" y="0.1089" z="0.1148" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="320.4" x="0" y="1" z="0" /> <translate x="16.23" y="0.01597" z="0" /> <rotate angle="215.1" x="-0.6206" y="1" z="-0.8178" /> <scale x="0.08409" y="0.1076" z="0.113" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="253.9" x="0" y="1" z="0" /> <translate x="16.35" y="-0.4543" z="0" /> <rotate angle="230.6" x="0.8193" y="1" z="-0.8215" /> <scale x="0.08528" y="0.07947" z="0.1161" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279" x="0" y="1" z="0" /> <translate x="14.93" y="-0.3057" z="0" /> <rotate angle="27.77" x="0.01932" y="1" z="0.5906" /> <scale x="0.0444" y="0.04047" z="0.05696" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="42.06" x="0" y="1" z="0" /> <translate x="16.68" y="-0.3061" z="0" /> <rotate angle="79.04" x="-0.1623" y="1" z="0.4142" /> <scale x="0.1127" y="0.0851" z="0.09801" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="337.3" x="0" y="1" z="0" /> <translate x="16.02" y="0.3534" z="0" /> <rotate angle="47.58" x="0.6175" y="1" z="-0.7711" /> <scale x="0.06943" y="0.07611" z="0.07078" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.9" x="0" y="1" z="0" /> <translate x="15.95" y="-0.1071" z="0" /> <rotate angle="145.7" x="-0.8155" y="1" z="-0.04283" /> <scale x="0.06269" y="0.05622" z="0.09653" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.1" x="0" y="1" z="0" /> <translate x="16.9" y="0.2107" z="0" /> <rotate angle="40.34" x="0.07916" y="1" z="-0.2841" /> <scale x="0.04816" y="0.04599" z="0.05451" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="351.8" x="0" y="1" z="0" /> <translate x="16.31" y="0.06543" z="0" /> <rotate angle="136.3" x="0.1284" y="1" z="-0.8198" /> <scale x="0.08059" y="0.07311" z="0.09588" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="151.4" x="0" y="1" z="0" /> <translate x="16.87" y="-0.3349" z="0" /> <rotate angle="256.2" x="-0.6008" y="1" z="0.2341" /> <scale x="0.128" y="0.09645" z="0.1001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="5.745" x="0" y="1" z="0" /> <translate x="15.28" y="0.2461" z="0" /> <rotate angle="315.5" x="-0.8166" y="1" z="0.9008" /> <scale x="0.05081" y="0.04991" z="0.03973" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="341.6" x="0" y="1" z="0" /> <translate x="16.13" y="0.4482" z="0" /> <rotate angle="233.3" x="0.5531" y="1" z="-0.7014" /> <scale x="0.09746" y="0.0493" z="0.09384" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="29.99" x="0" y="1" z="0" /> <translate x="15.95" y="-0.7015" z="0" /> <rotate angle="348.8" x="-0.4939" y="1" z="0.6395" /> <scale x="0.1052" y="0.06352" z="0.09843" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="345.9" x="0" y="1" z="0" /> <translate x="16.25" y="-0.339" z="0" /> <rotate angle="62.49" x="0.799" y="1" z="-0.2756" /> <scale x="0.0636" y="0.0517" z="0.07123" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="315.2" x="0" y="1" z="0" /> <translate x="16.03" y="0.1335" z="0" /> <rotate angle="87.75" x="0.1284" y="1" z="-0.3766" /> <scale x="0.1496" y="0.1069" z="0.1171" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="298.2" x="0" y="1" z="0" /> <translate x="14.98" y="-0.2081" z="0" /> <rotate angle="128.6" x="0.9147" y="1" z="0.9115" /> <scale x="0.07979" y="0.07726" z="0.1008" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="189.4" x="0" y="1" z="0" /> <translate x="16.03" y="-0.2412" z="0" /> <rotate angle="331.9" x="0.2471" y="1" z="0.3901" /> <scale x="0.0678" y="0.04588" z="0.06686" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.6" x="0" y="1" z="0" /> <translate x="15.16" y="-0.1216" z="0" /> <rotate angle="156.6" x="-0.88" y="1" z="0.2141" /> <scale x="0.07248" y="0.04231" z="0.04394" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.19" x="0" y="1" z="0" /> <translate x="15.33" y="0.03194" z="0" /> <rotate angle="209.5" x="-0.02613" y="1" z="-0.1573" /> <scale x="0.1222" y="0.05892" z="0.1099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.003" x="0" y="1" z="0" /> <translate x="15.6" y="-0.313" z="0" /> <rotate angle="286" x="-0.01616" y="1" z="-0.001187" /> <scale x="0.117" y="0.1215" z="0.1536" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.7" x="0" y="1" z="0" /> <translate x="15.13" y="-0.04622" z="0" /> <rotate angle="344.1" x="0.8616" y="1" z="-0.1882" /> <scale x="0.04263" y="0.04798" z="0.05855" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178.6" x="0" y="1" z="0" /> <translate x="15.11" y="0.008222" z="0" /> <rotate angle="171.8" x="0.994" y="1" z="-0.7227" /> <scale x="0.06756" y="0.034" z="0.04494" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.95" x="0" y="1" z="0" /> <translate x="16.48" y="-0.4234" z="0" /> <rotate angle="111.5" x="0.6963" y="1" z="-0.7956" /> <scale x="0.08835" y="0.04269" z="0.05921" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="242.6" x="0" y="1" z="0" /> <translate x="16.67" y="0.6256" z="0" /> <rotate angle="87.51" x="0.4702" y="1" z="0.1501" /> <scale x="0.0441" y="0.03062" z="0.03445" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="46.96" x="0" y="1" z="0" /> <translate x="15.47" y="-0.1021" z="0" /> <rotate angle="346.1" x="0.9561" y="1" z="-0.5866" /> <scale x="0.05769" y="0.04142" z="0.04518" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="91.56" x="0" y="1" z="0" /> <translate x="15.28" y="-0.326" z="0" /> <rotate angle="240.7" x="0.8983" y="1" z="-0.9002" /> <scale x="0.1009" y="0.07035" z="0.07702" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175" x="0" y="1" z="0" /> <translate x="15.18" y="-0.3393" z="0" /> <rotate angle="345.3" x="0.1593" y="1" z="0.1913" /> <scale x="0.1028" y="0.1003" z="0.1182" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="350.8" x="0" y="1" z="0" /> <translate x="16.51" y="-0.08582" z="0" /> <rotate angle="238.2" x="0.8977" y="1" z="0.2145" /> <scale x="0.09075" y="0.1192" z="0.1549" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="268.5" x="0" y="1" z="0" /> <translate x="16.09" y="0.1393" z="0" /> <rotate angle="44.89" x="0.1181" y="1" z="-0.4701" /> <scale x="0.04485" y="0.05385" z="0.05827" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="94.44" x="0" y="1" z="0" /> <translate x="16.65" y="-0.428" z="0" /> <rotate angle="128.7" x="0.5572" y="1" z="0.7688" /> <scale x="0.1092" y="0.08861" z="0.1089" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.3" x="0" y="1" z="0" /> <translate x="16.32" y="-0.3933" z="0" /> <rotate angle="118.7" x="0.99" y="1" z="0.4381" /> <scale x="0.04185" y="0.0519" z="0.06923" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="115.6" x="0" y="1" z="0" /> <translate x="16.42" y="0.1069" z="0" /> <rotate angle="190.3" x="0.05447" y="1" z="-0.4113" /> <scale x="0.1173" y="0.08663" z="0.1131" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="21.65" x="0" y="1" z="0" /> <translate x="16.16" y="-0.16" z="0" /> <rotate angle="6.229" x="-0.7415" y="1" z="-0.9634" /> <scale x="0.1168" y="0.07934" z="0.127" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.6" x="0" y="1" z="0" /> <translate x="15.95" y="0.06006" z="0" /> <rotate angle="24.98" x="0.3115" y="1" z="0.01636" /> <scale x="0.0291" y="0.03972" z="0.04965" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="193.8" x="0" y="1" z="0" /> <translate x="16.58" y="0.4231" z="0" /> <rotate angle="41.91" x="0.6446" y="1" z="-0.3609" /> <scale x="0.1236" y="0.08527" z="0.1221" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="331.5" x="0" y="1" z="0" /> <translate x="16.48" y="0.5742" z="0" /> <rotate angle="194.1" x="0.1362" y="1" z="0.4359" /> <scale x="0.07625" y="0.06864" z="0.05524" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="123.1" x="0" y="1" z="0" /> <translate x="16.11" y="-0.1233" z="0" /> <rotate angle="133" x="0.05231" y="1" z="-0.03213" /> <scale x="0.0987" y="0.09271" z="0.132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="301.9" x="0" y="1" z="0" /> <translate x="15.44" y="-0.07859" z="0" /> <rotate angle="263" x="-0.1753" y="1" z="-0.9454" /> <scale x="0.07824" y="0.09786" z="0.09889" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.8" x="0" y="1" z="0" /> <translate x="16.04" y="0.3405" z="0" /> <rotate angle="10.37" x="-0.507" y="1" z="-0.3255" /> <scale x="0.062" y="0.04018" z="0.04695" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="233.8" x="0" y="1" z="0" /> <translate x="15.25" y="-0.2769" z="0" /> <rotate angle="224.2" x="-0.8328" y="1" z="0.3133" /> <scale x="0.1011" y="0.07331" z="0.1045" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.2" x="0" y="1" z="0" /> <translate x="16.42" y="0.02607" z="0" /> <rotate angle="234" x="-0.989" y="1" z="0.6498" /> <scale x="0.1133" y="0.1169" z="0.1042" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="160.6" x="0" y="1" z="0" /> <translate x="15.81" y="-0.3378" z="0" /> <rotate angle="97.37" x="0.8633" y="1" z="-0.4343" /> <scale x="0.0677" y="0.05165" z="0.04447" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="105.6" x="0" y="1" z="0" /> <translate x="16.06" y="0.005005" z="0" /> <rotate angle="80.97" x="-0.658" y="1" z="-0.1105" /> <scale x="0.09329" y="0.07303" z="0.05718" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="102.2" x="0" y="1" z="0" /> <translate x="16.25" y="0.1014" z="0" /> <rotate angle="155.5" x="-0.2729" y="1" z="0.4547" /> <scale x="0.0325" y="0.03066" z="0.03305" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="348.1" x="0" y="1" z="0" /> <translate x="16.85" y="-0.08875" z="0" /> <rotate angle="318.1" x="0.7701" y="1" z="-0.7197" /> <scale x="0.08454" y="0.05083" z="0.08301" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="59.79" x="0" y="1" z="0" /> <translate x="16.7" y="-0.1928" z="0" /> <rotate angle="286.1" x="-0.356" y="1" z="-0.9943" /> <scale x="0.04933" y="0.02806" z="0.0526" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="263.9" x="0" y="1" z="0" /> <translate x="16.9" y="-0.5612" z="0" /> <rotate angle="348.7" x="-0.2699" y="1" z="-0.558" /> <scale x="0.08814" y="0.07012" z="0.1138" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="358.7" x="0" y="1" z="0" /> <translate x="15.75" y="-0.2824" z="0" /> <rotate angle="144.2" x="-0.1558" y="1" z="0.6044" /> <scale x="0.1357" y="0.08289" z="0.1277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349.5" x="0" y="1" z="0" /> <translate x="16.41" y="0.1069" z="0" /> <rotate angle="191.4" x="-0.2245" y="1" z="-0.986" /> <scale x="0.1237" y="0.1001" z="0.1316" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="189.7" x="0" y="1" z="0" /> <translate x="15.61" y="1.105" z="0" /> <rotate angle="282.1" x="0.3462" y="1" z="0.3458" /> <scale x="0.08521" y="0.04103" z="0.06198" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175.7" x="0" y="1" z="0" /> <translate x="15.08" y="0.002421" z="0" /> <rotate angle="289.4" x="-0.01122" y="1" z="-0.04888" /> <scale x="0.1328" y="0.09083" z="0.1191" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.4" x="0" y="1" z="0" /> <translate x="16.37" y="-0.02871" z="0" /> <rotate angle="323.7" x="0.8803" y="1" z="0.5553" /> <scale x="0.1017" y="0.09553" z="0.1018" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="137.2" x="0" y="1" z="0" /> <translate x="15.6" y="-0.3147" z="0" /> <rotate angle="334.2" x="-0.8717" y="1" z="0.7825" /> <scale x="0.08397" y="0.04847" z="0.08116" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206" x="0" y="1" z="0" /> <translate x="16.89" y="-0.09433" z="0" /> <rotate angle="315.8" x="0.4426" y="1" z="-0.5648" /> <scale x="0.1027" y="0.06975" z="0.1307" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.8" x="0" y="1" z="0" /> <translate x="15.93" y="-0.5495" z="0" /> <rotate angle="225.7" x="0.9527" y="1" z="0.8168" /> <scale x="0.0723" y="0.05697" z="0.09374" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="63.87" x="0" y="1" z="0" /> <translate x="16.44" y="-0.3464" z="0" /> <rotate angle="133.1" x="0.5648" y="1" z="-0.01282" /> <scale x="0.1037" y="0.06531" z="0.1004" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="231.6" x="0" y="1" z="0" /> <translate x="16.89" y="0.3207" z="0" /> <rotate angle="232.6" x="0.661" y="1" z="0.7809" /> <scale x="0.04584" y="0.0625" z="0.0662" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.9" x="0" y="1" z="0" /> <translate x="16.87" y="-0.4354" z="0" /> <rotate angle="123.2" x="-0.176" y="1" z="0.6957" /> <scale x="0.1054" y="0.08821" z="0.1057" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="21.83" x="0" y="1" z="0" /> <translate x="16.88" y="0.3581" z="0" /> <rotate angle="275.3" x="0.7481" y="1" z="-0.2362" /> <scale x="0.1151" y="0.09525" z="0.09779" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.7" x="0" y="1" z="0" /> <translate x="15.34" y="-0.002993" z="0" /> <rotate angle="1.342" x="-0.2855" y="1" z="0.1504" /> <scale x="0.0947" y="0.08372" z="0.07933" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="66.47" x="0" y="1" z="0" /> <translate x="15.98" y="0.6842" z="0" /> <rotate angle="267.2" x="0.499" y="1" z="-0.2489" /> <scale x="0.05939" y="0.06206" z="0.06348" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.4" x="0" y="1" z="0" /> <translate x="16.59" y="-0.4371" z="0" /> <rotate angle="348.7" x="0.2326" y="1" z="-0.1854" /> <scale x="0.1047" y="0.09791" z="0.07172" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="326.6" x="0" y="1" z="0" /> <translate x="16.69" y="-0.1467" z="0" /> <rotate angle="206.6" x="0.6607" y="1" z="-0.7364" /> <scale x="0.06611" y="0.07957" z="0.08874" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="304" x="0" y="1" z="0" /> <translate x="15.52" y="-0.0007881" z="0" /> <rotate angle="61.9" x="-0.4219" y="1" z="-0.2539" /> <scale x="0.04268" y="0.04025" z="0.06268" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.4" x="0" y="1" z="0" /> <translate x="15.61" y="0.09654" z="0" /> <rotate angle="260.6" x="-0.7323" y="1" z="-0.9039" /> <scale x="0.07925" y="0.06193" z="0.1051" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="240.8" x="0" y="1" z="0" /> <translate x="15.03" y="0.4787" z="0" /> <rotate angle="126.7" x="0.7551" y="1" z="0.8193" /> <scale x="0.05148" y="0.03388" z="0.04097" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271.1" x="0" y="1" z="0" /> <translate x="16.17" y="-0.2414" z="0" /> <rotate angle="143.2" x="0.6736" y="1" z="-0.398" /> <scale x="0.09318" y="0.07984" z="0.09239" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146.1" x="0" y="1" z="0" /> <translate x="16.26" y="0.3135" z="0" /> <rotate angle="284.2" x="-0.6243" y="1" z="-0.04495" /> <scale x="0.07434" y="0.05403" z="0.0721" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="102.3" x="0" y="1" z="0" /> <translate x="16.06" y="-0.07221" z="0" /> <rotate angle="232.7" x="0.3555" y="1" z="-0.5576" /> <scale x="0.08431" y="0.08708" z="0.08905" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.01" x="0" y="1" z="0" /> <translate x="15.51" y="-0.3494" z="0" /> <rotate angle="72.44" x="-0.07954" y="1" z="0.9018" /> <scale x="0.1394" y="0.08989" z="0.1156" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="32.87" x="0" y="1" z="0" /> <translate x="15.69" y="0.6517" z="0" /> <rotate angle="18.73" x="0.3812" y="1" z="0.02801" /> <scale x="0.0695" y="0.04149" z="0.05715" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.3" x="0" y="1" z="0" /> <translate x="16.34" y="-0.009998" z="0" /> <rotate angle="259.4" x="-0.01306" y="1" z="-0.2773" /> <scale x="0.06625" y="0.03878" z="0.07898" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="27.87" x="0" y="1" z="0" /> <translate x="16.01" y="-0.2731" z="0" /> <rotate angle="169.2" x="0.5832" y="1" z="-0.1771" /> <scale x="0.08443" y="0.07009" z="0.1218" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353.6" x="0" y="1" z="0" /> <translate x="16.64" y="-0.1881" z="0" /> <rotate angle="294.7" x="-0.4942" y="1" z="0.009702" /> <scale x="0.09006" y="0.08606" z="0.1042" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.7" x="0" y="1" z="0" /> <translate x="16.07" y="0.3912" z="0" /> <rotate angle="307.8" x="0.1129" y="1" z="0.4807" /> <scale x="0.04921" y="0.0323" z="0.03296" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="266.4" x="0" y="1" z="0" /> <translate x="16.14" y="0.1019" z="0" /> <rotate angle="10.19" x="-0.7274" y="1" z="-0.6512" /> <scale x="0.05587" y="0.0598" z="0.05821" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.5" x="0" y="1" z="0" /> <translate x="15.81" y="-0.06098" z="0" /> <rotate angle="32.91" x="-0.8866" y="1" z="-0.6981" /> <scale x="0.05787" y="0.06637" z="0.06971" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="144.3" x="0" y="1" z="0" /> <translate x="15.23" y="-0.2037" z="0" /> <rotate angle="347.5" x="-0.8318" y="1" z="0.2999" /> <scale x="0.1301" y="0.07744" z="0.07888" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="272.4" x="0" y="1" z="0" /> <translate x="15.87" y="0.04753" z="0" /> <rotate angle="322.9" x="0.6982" y="1" z="-0.1272" /> <scale x="0.09476" y="0.1068" z="0.1496" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="184.2" x="0" y="1" z="0" /> <translate x="16.6" y="-0.1956" z="0" /> <rotate angle="111.3" x="-0.2951" y="1" z="0.9491" /> <scale x="0.03522" y="0.0281" z="0.05386" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.8" x="0" y="1" z="0" /> <translate x="15.77" y="0.1842" z="0" /> <rotate angle="151.5" x="0.9456" y="1" z="-0.4598" /> <scale x="0.04549" y="0.03545" z="0.06281" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.08" x="0" y="1" z="0" /> <translate x="16.7" y="0.5492" z="0" /> <rotate angle="354.1" x="0.1161" y="1" z="0.8876" /> <scale x="0.08145" y="0.08738" z="0.08961" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="335" x="0" y="1" z="0" /> <translate x="15.65" y="0.2801" z="0" /> <rotate angle="247.7" x="0.5234" y="1" z="-0.6127" /> <scale x="0.1162" y="0.08812" z="0.07298" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="34.27" x="0" y="1" z="0" /> <translate x="15.03" y="-0.1595" z="0" /> <rotate angle="154.2" x="-0.6348" y="1" z="-0.1469" /> <scale x="0.1104" y="0.1161" z="0.1326" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="218.6" x="0" y="1" z="0" /> <translate x="16.62" y="-0.04541" z="0" /> <rotate angle="247.5" x="0.2947" y="1" z="0.6064" /> <scale x="0.1076" y="0.07329" z="0.1322" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="292.4" x="0" y="1" z="0" /> <translate x="16.15" y="0.0786" z="0" /> <rotate angle="230.9" x="-0.3879" y="1" z="0.8743" /> <scale x="0.1376" y="0.07981" z="0.1003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="100.4" x="0" y="1" z="0" /> <translate x="15.87" y="-0.163" z="0" /> <rotate angle="260.4" x="0.1382" y="1" z="0.8923" /> <scale x="0.1079" y="0.06157" z="0.1054" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="318.1" x="0" y="1" z="0" /> <translate x="16.4" y="-0.1005" z="0" /> <rotate angle="124.9" x="-0.2251" y="1" z="0.6455" /> <scale x="0.06527" y="0.03871" z="0.065" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="302.7" x="0" y="1" z="0" /> <translate x="16.39" y="-0.0296" z="0" /> <rotate angle="218.7" x="-0.8422" y="1" z="0.8033" /> <scale x="0.08193" y="0.07973" z="0.1007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="16.43" x="0" y="1" z="0" /> <translate x="15.13" y="-0.1253" z="0" /> <rotate angle="359.4" x="0.3138" y="1" z="0.9643" /> <scale x="0.1199" y="0.07182" z="0.1342" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.4" x="0" y="1" z="0" /> <translate x="15.85" y="-0.1946" z="0" /> <rotate angle="134.1" x="0.4079" y="1" z="-0.2682" /> <scale x="0.1442" y="0.1003" z="0.08567" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="59.96" x="0" y="1" z="0" /> <translate x="15.81" y="0.2511" z="0" /> <rotate angle="38.58" x="0.2625" y="1" z="0.287" /> <scale x="0.05556" y="0.03351" z="0.0617" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="71.6" x="0" y="1" z="0" /> <translate x="16.15" y="0.3075" z="0" /> <rotate angle="301" x="0.2363" y="1" z="-0.5126" /> <scale x="0.09564" y="0.06028" z="0.08818" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="120.3" x="0" y="1" z="0" /> <translate x="16.66" y="0.3772" z="0" /> <rotate angle="303.1" x="-0.08986" y="1" z="-0.4165" /> <scale x="0.08258" y="0.05181" z="0.06584" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.6" x="0" y="1" z="0" /> <translate x="15" y="0.1306" z="0" /> <rotate angle="114.3" x="-0.8467" y="1" z="-0.3643" /> <scale x="0.05665" y="0.04277" z="0.03871" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="187.6" x="0" y="1" z="0" /> <translate x="16.4" y="-0.6786" z="0" /> <rotate angle="242.1" x="-0.7393" y="1" z="0.7984" /> <scale x="0.1351" y="0.08016" z="0.1014" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="19.53" x="0" y="1" z="0" /> <translate x="15.01" y="-0.02515" z="0" /> <rotate angle="42.65" x="-0.3289" y="1" z="-0.2623" /> <scale x="0.1224" y="0.1066" z="0.1371" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="265.6" x="0" y="1" z="0" /> <translate x="16.46" y="-0.07529" z="0" /> <rotate angle="221.7" x="0.9905" y="1" z="-0.9494" /> <scale x="0.1019" y="0.05461" z="0.07414" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.8" x="0" y="1" z="0" /> <translate x="15.82" y="-0.2078" z="0" /> <rotate angle="114.1" x="0.5108" y="1" z="0.4289" /> <scale x="0.1055" y="0.05592" z="0.09277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="149.7" x="0" y="1" z="0" /> <translate x="15.2" y="0.05005" z="0" /> <rotate angle="248.3" x="0.6135" y="1" z="-0.4682" /> <scale x="0.1041" y="0.08888" z="0.07682" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="325.1" x="0" y="1" z="0" /> <translate x="15.53" y="-0.5414" z="0" /> <rotate angle="281.5" x="-0.2588" y="1" z="-0.08354" /> <scale x="0.1323" y="0.1247" z="0.1551" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.4" x="0" y="1" z="0" /> <translate x="16.51" y="-0.6481" z="0" /> <rotate angle="104.7" x="-0.9049" y="1" z="0.1396" /> <scale x="0.06025" y="0.03916" z="0.04775" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="223.3" x="0" y="1" z="0" /> <translate x="15.69" y="0.376" z="0" /> <rotate angle="118.7" x="-0.9576" y="1" z="-0.6802" /> <scale x="0.1149" y="0.09763" z="0.08398" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="305.9" x="0" y="1" z="0" /> <translate x="15.17" y="-0.2806" z="0" /> <rotate angle="347.7" x="-0.2029" y="1" z="0.9761" /> <scale x="0.1229" y="0.09368" z="0.1286" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="274.5" x="0" y="1" z="0" /> <translate x="15.46" y="-0.1934" z="0" /> <rotate angle="320.8" x="0.3408" y="1" z="0.186" /> <scale x="0.07053" y="0.06525" z="0.05282" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146.5" x="0" y="1" z="0" /> <translate x="15.66" y="-0.4608" z="0" /> <rotate angle="6.767" x="0.8825" y="1" z="-0.6133" /> <scale x="0.09009" y="0.07589" z="0.06006" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="293.1" x="0" y="1" z="0" /> <translate x="15.71" y="0.3095" z="0" /> <rotate angle="19.59" x="-0.9771" y="1" z="-0.4253" /> <scale x="0.0426" y="0.04646" z="0.06384" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="317.2" x="0" y="1" z="0" /> <translate x="16.4" y="-0.01453" z="0" /> <rotate angle="181.3" x="-0.5258" y="1" z="-0.1416" /> <scale x="0.08718" y="0.05532" z="0.07075" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="269.2" x="0" y="1" z="0" /> <translate x="15.91" y="0.3554" z="0" /> <rotate angle="139.6" x="0.1191" y="1" z="-0.2712" /> <scale x="0.04095" y="0.03729" z="0.03778" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="65.82" x="0" y="1" z="0" /> <translate x="16.65" y="0.698" z="0" /> <rotate angle="225.3" x="0.7668" y="1" z="-0.3619" /> <scale x="0.05012" y="0.03971" z="0.04591" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="21.63" x="0" y="1" z="0" /> <translate x="15.3" y="0.3047" z="0" /> <rotate angle="116.6" x="0.3802" y="1" z="0.136" /> <scale x="0.1261" y="0.1073" z="0.1112" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="328.8" x="0" y="1" z="0" /> <translate x="15.22" y="-0.2966" z="0" /> <rotate angle="230.3" x="-0.3416" y="1" z="0.3868" /> <scale x="0.1192" y="0.1113" z="0.09312" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107" x="0" y="1" z="0" /> <translate x="15.27" y="0.4472" z="0" /> <rotate angle="149" x="-0.8692" y="1" z="0.6173" /> <scale x="0.07283" y="0.05683" z="0.08013" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="92.3" x="0" y="1" z="0" /> <translate x="16.34" y="-0.3784" z="0" /> <rotate angle="317.4" x="0.6138" y="1" z="0.06765" /> <scale x="0.03576" y="0.03846" z="0.04173" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353.9" x="0" y="1" z="0" /> <translate x="14.9" y="0.02613" z="0" /> <rotate angle="53.91" x="0.1606" y="1" z="-0.4578" /> <scale x="0.07762" y="0.04729" z="0.09302" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="137.4" x="0" y="1" z="0" /> <translate x="15.83" y="-0.05267" z="0" /> <rotate angle="38.28" x="-0.5538" y="1" z="-0.4372" /> <scale x="0.1076" y="0.06326" z="0.1284" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="131.2" x="0" y="1" z="0" /> <translate x="15.88" y="0.208" z="0" /> <rotate angle="92.72" x="-0.2895" y="1" z="-0.1102" /> <scale x="0.09226" y="0.1006" z="0.1303" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="319.3" x="0" y="1" z="0" /> <translate x="16.45" y="-0.1313" z="0" /> <rotate angle="230" x="-0.9191" y="1" z="0.2961" /> <scale x="0.08592" y="0.05586" z="0.06747" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.8" x="0" y="1" z="0" /> <translate x="15.12" y="0.01676" z="0" /> <rotate angle="124.5" x="0.1053" y="1" z="-0.2182" /> <scale x="0.09411" y="0.05466" z="0.07895" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="123.9" x="0" y="1" z="0" /> <translate x="16.75" y="-0.4495" z="0" /> <rotate angle="132.2" x="0.3601" y="1" z="-0.6463" /> <scale x="0.06872" y="0.05233" z="0.08557" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.2" x="0" y="1" z="0" /> <translate x="15.44" y="-1.194" z="0" /> <rotate angle="122.8" x="0.102" y="1" z="0.8618" /> <scale x="0.1124" y="0.1199" z="0.1271" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="249.7" x="0" y="1" z="0" /> <translate x="16.55" y="-0.4441" z="0" /> <rotate angle="109.4" x="0.526" y="1" z="0.05433" /> <scale x="0.06306" y="0.04503" z="0.05728" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="115.3" x="0" y="1" z="0" /> <translate x="16.88" y="-0.197" z="0" /> <rotate angle="138.5" x="0.9107" y="1" z="0.8116" /> <scale x="0.1213" y="0.1025" z="0.1224" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241.7" x="0" y="1" z="0" /> <translate x="15.77" y="-0.107" z="0" /> <rotate angle="289.3" x="-0.9574" y="1" z="-0.1995" /> <scale x="0.1438" y="0.1006" z="0.1176" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="90.22" x="0" y="1" z="0" /> <translate x="16.12" y="-0.0004272" z="0" /> <rotate angle="41.38" x="-0.9739" y="1" z="0.6708" /> <scale x="0.07649" y="0.06892" z="0.06802" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="168.6" x="0" y="1" z="0" /> <translate x="15.78" y="0.1604" z="0" /> <rotate angle="170.4" x="0.1466" y="1" z="-0.5554" /> <scale x="0.04957" y="0.02479" z="0.03577" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="232.5" x="0" y="1" z="0" /> <translate x="16.18" y="0.03055" z="0" /> <rotate angle="104.3" x="-0.5736" y="1" z="-0.9393" /> <scale x="0.09726" y="0.0924" z="0.09797" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.6" x="0" y="1" z="0" /> <translate x="15.45" y="-0.02086" z="0" /> <rotate angle="227.6" x="0.2079" y="1" z="-0.149" /> <scale x="0.07984" y="0.0932" z="0.1352" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="296.1" x="0" y="1" z="0" /> <translate x="15.97" y="-0.6414" z="0" /> <rotate angle="242.2" x="0.6686" y="1" z="0.3074" /> <scale x="0.07149" y="0.05652" z="0.05822" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="3.738" x="0" y="1" z="0" /> <translate x="15.71" y="0.01894" z="0" /> <rotate angle="6.115" x="0.4081" y="1" z="-0.6673" /> <scale x="0.09489" y="0.06956" z="0.07679" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="216.5" x="0" y="1" z="0" /> <translate x="15.95" y="-0.1846" z="0" /> <rotate angle="314.2" x="-0.6309" y="1" z="0.4405" /> <scale x="0.0806" y="0.104" z="0.1207" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="136.2" x="0" y="1" z="0" /> <translate x="16.3" y="-0.1146" z="0" /> <rotate angle="54.5" x="0.7916" y="1" z="-0.3356" /> <scale x="0.1206" y="0.09857" z="0.1414" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="319.5" x="0" y="1" z="0" /> <translate x="15.19" y="-0.3401" z="0" /> <rotate angle="72.08" x="0.4485" y="1" z="0.4747" /> <scale x="0.05392" y="0.03561" z="0.0493" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="247" x="0" y="1" z="0" /> <translate x="15.17" y="0.4426" z="0" /> <rotate angle="294.5" x="0.3105" y="1" z="0.6547" /> <scale x="0.05347" y="0.03876" z="0.05961" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.7" x="0" y="1" z="0" /> <translate x="15.48" y="0.1352" z="0" /> <rotate angle="184.3" x="-0.08976" y="1" z="0.8384" /> <scale x="0.05108" y="0.03943" z="0.04914" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="135.5" x="0" y="1" z="0" /> <translate x="15.18" y="0.565" z="0" /> <rotate angle="177.4" x="-0.01973" y="1" z="-0.2251" /> <scale x="0.1558" y="0.09347" z="0.09572" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="283" x="0" y="1" z="0" /> <translate x="15.4" y="-0.1787" z="0" /> <rotate angle="84.23" x="0.4498" y="1" z="-0.4523" /> <scale x="0.1053" y="0.09086" z="0.1525" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="147.3" x="0" y="1" z="0" /> <translate x="15.84" y="0.01421" z="0" /> <rotate angle="158.5" x="0.4805" y="1" z="0.09419" /> <scale x="0.1565" y="0.08274" z="0.0892" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="345.9" x="0" y="1" z="0" /> <translate x="16.87" y="0.6514" z="0" /> <rotate angle="141.8" x="0.5024" y="1" z="-0.3675" /> <scale x="0.08692" y="0.07717" z="0.07498" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="66.63" x="0" y="1" z="0" /> <translate x="15.98" y="0.4004" z="0" /> <rotate angle="150.6" x="-0.1129" y="1" z="0.7552" /> <scale x="0.04786" y="0.03451" z="0.05924" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="106.9" x="0" y="1" z="0" /> <translate x="15.8" y="-0.3064" z="0" /> <rotate angle="120.5" x="0.258" y="1" z="-0.1571" /> <scale x="0.1133" y="0.1046" z="0.1397" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="299.2" x="0" y="1" z="0" /> <translate x="16.01" y="-0.06664" z="0" /> <rotate angle="117.2" x="-0.9712" y="1" z="0.5383" /> <scale x="0.09596" y="0.06772" z="0.09434" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="188.9" x="0" y="1" z="0" /> <translate x="15.86" y="-0.4518" z="0" /> <rotate angle="14.66" x="0.7379" y="1" z="0.01612" /> <scale x="0.07651" y="0.06724" z="0.1169" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="348.1" x="0" y="1" z="0" /> <translate x="16.62" y="-0.2691" z="0" /> <rotate angle="356.8" x="0.4977" y="1" z="0.02712" /> <scale x="0.09183" y="0.06204" z="0.0895" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="267.2" x="0" y="1" z="0" /> <translate x="15.89" y="0.1754" z="0" /> <rotate angle="204.5" x="0.1172" y="1" z="-0.7937" /> <scale x="0.08787" y="0.08989" z="0.1193" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="203.6" x="0" y="1" z="0" /> <translate x="16.76" y="0.02902" z="0" /> <rotate angle="279.1" x="-0.9354" y="1" z="0.6804" /> <scale x="0.07099" y="0.04485" z="0.06653" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="188.5" x="0" y="1" z="0" /> <translate x="15.39" y="0.6036" z="0" /> <rotate angle="25.26" x="-0.5374" y="1" z="0.2688" /> <scale x="0.06987" y="0.06065" z="0.05459" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="145.1" x="0" y="1" z="0" /> <translate x="16.43" y="-0.04806" z="0" /> <rotate angle="85.12" x="0.3329" y="1" z="-0.7226" /> <scale x="0.07328" y="0.07852" z="0.1013" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349.9" x="0" y="1" z="0" /> <translate x="16" y="-0.3317" z="0" /> <rotate angle="221.2" x="-0.243" y="1" z="0.3857" /> <scale x="0.1354" y="0.08435" z="0.1401" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="273.7" x="0" y="1" z="0" /> <translate x="16.26" y="0.1806" z="0" /> <rotate angle="124" x="-0.6177" y="1" z="-0.5119" /> <scale x="0.117" y="0.1183" z="0.1579" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.3" x="0" y="1" z="0" /> <translate x="15.19" y="0.89" z="0" /> <rotate angle="146.8" x="0.4201" y="1" z="-0.4825" /> <scale x="0.0699" y="0.03727" z="0.06548" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172.3" x="0" y="1" z="0" /> <translate x="15.33" y="0.6961" z="0" /> <rotate angle="194.8" x="-0.7188" y="1" z="-0.1766" /> <scale x="0.06402" y="0.07108" z="0.0673" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="315.1" x="0" y="1" z="0" /> <translate x="16.55" y="0.06918" z="0" /> <rotate angle="46.86" x="0.3011" y="1" z="0.09129" /> <scale x="0.1419" y="0.07866" z="0.08311" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="132.9" x="0" y="1" z="0" /> <translate x="16.32" y="0.08994" z="0" /> <rotate angle="288.1" x="0.5223" y="1" z="-0.1261" /> <scale x="0.06078" y="0.07059" z="0.06287" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="163.2" x="0" y="1" z="0" /> <translate x="15.31" y="0.4705" z="0" /> <rotate angle="132.5" x="-0.4676" y="1" z="-0.674" /> <scale x="0.05874" y="0.03932" z="0.05453" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="274.5" x="0" y="1" z="0" /> <translate x="15.77" y="0.4087" z="0" /> <rotate angle="280" x="-0.938" y="1" z="0.8497" /> <scale x="0.04512" y="0.03571" z="0.0558" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="252.9" x="0" y="1" z="0" /> <translate x="16.56" y="0.5822" z="0" /> <rotate angle="313.5" x="-0.43" y="1" z="0.8017" /> <scale x="0.07501" y="0.04971" z="0.06685" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.1" x="0" y="1" z="0" /> <translate x="16.74" y="0.2329" z="0" /> <rotate angle="192" x="0.1002" y="1" z="-0.5766" /> <scale x="0.102" y="0.08028" z="0.08194" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="93.25" x="0" y="1" z="0" /> <translate x="16.17" y="0.2836" z="0" /> <rotate angle="46.89" x="0.1415" y="1" z="-0.4094" /> <scale x="0.06508" y="0.05271" z="0.05289" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="37.8" x="0" y="1" z="0" /> <translate x="16.32" y="-0.2594" z="0" /> <rotate angle="210.8" x="-0.5586" y="1" z="-0.06964" /> <scale x="0.07061" y="0.06018" z="0.05671" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209" x="0" y="1" z="0" /> <translate x="15.51" y="-0.1014" z="0" /> <rotate angle="149.1" x="-0.7045" y="1" z="0.09255" /> <scale x="0.09682" y="0.05831" z="0.07284" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="213.5" x="0" y="1" z="0" /> <translate x="16.15" y="0.3601" z="0" /> <rotate angle="212.9" x="0.6552" y="1" z="0.1" /> <scale x="0.08419" y="0.1039" z="0.1377" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="156.4" x="0" y="1" z="0" /> <translate x="15.22" y="-0.3161" z="0" /> <rotate angle="186.5" x="0.8899" y="1" z="-0.256" /> <scale x="0.09391" y="0.0764" z="0.1029" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="6.729" x="0" y="1" z="0" /> <translate x="15.75" y="-0.5828" z="0" /> <rotate angle="306.6" x="0.1321" y="1" z="-0.7283" /> <scale x="0.04363" y="0.05424" z="0.0497" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="187.5" x="0" y="1" z="0" /> <translate x="16.44" y="-0.153" z="0" /> <rotate angle="214" x="0.353" y="1" z="0.2044" /> <scale x="0.07658" y="0.03744" z="0.04745" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.4" x="0" y="1" z="0" /> <translate x="15.3" y="0.4165" z="0" /> <rotate angle="102.7" x="0.3841" y="1" z="0.135" /> <scale x="0.06717" y="0.05431" z="0.08806" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="102.3" x="0" y="1" z="0" /> <translate x="16.72" y="0.1239" z="0" /> <rotate angle="249.5" x="-0.2698" y="1" z="-0.7647" /> <scale x="0.05546" y="0.04265" z="0.07059" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="214.4" x="0" y="1" z="0" /> <translate x="15.57" y="-0.4854" z="0" /> <rotate angle="31.47" x="-0.5539" y="1" z="-0.1474" /> <scale x="0.02919" y="0.03722" z="0.04898" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="299.8" x="0" y="1" z="0" /> <translate x="15.52" y="-0.1596" z="0" /> <rotate angle="216.7" x="0.9435" y="1" z="0.4435" /> <scale x="0.09513" y="0.1213" z="0.09256" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="328.9" x="0" y="1" z="0" /> <translate x="15.6" y="0.7273" z="0" /> <rotate angle="140.9" x="0.541" y="1" z="0.1472" /> <scale x="0.07524" y="0.06256" z="0.05358" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="330.4" x="0" y="1" z="0" /> <translate x="15.77" y="-0.2104" z="0" /> <rotate angle="94.09" x="0.7926" y="1" z="0.6059" /> <scale x="0.06429" y="0.05701" z="0.09839" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.3" x="0" y="1" z="0" /> <translate x="15.5" y="0.1753" z="0" /> <rotate angle="337.2" x="-0.1194" y="1" z="-0.2644" /> <scale x="0.146" y="0.1128" z="0.09943" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="327.1" x="0" y="1" z="0" /> <translate x="16.54" y="0.001615" z="0" /> <rotate angle="94.79" x="-0.6161" y="1" z="0.1418" /> <scale x="0.0881" y="0.06497" z="0.08184" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="113.3" x="0" y="1" z="0" /> <translate x="15.33" y="0.2403" z="0" /> <rotate angle="200.6" x="-0.9488" y="1" z="-0.06132" /> <scale x="0.02842" y="0.03306" z="0.02891" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="222.8" x="0" y="1" z="0" /> <translate x="15.98" y="-0.2342" z="0" /> <rotate angle="335.5" x="0.9432" y="1" z="-0.2644" /> <scale x="0.07153" y="0.0588" z="0.07065" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.7" x="0" y="1" z="0" /> <translate x="15.73" y="0.04828" z="0" /> <rotate angle="120.9" x="-0.9922" y="1" z="-0.2242" /> <scale x="0.05861" y="0.04938" z="0.07816" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="315.7" x="0" y="1" z="0" /> <translate x="15.09" y="-0.2068" z="0" /> <rotate angle="218.6" x="0.905" y="1" z="0.9447" /> <scale x="0.09186" y="0.0811" z="0.07769" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="203.4" x="0" y="1" z="0" /> <translate x="15.58" y="-0.3325" z="0" /> <rotate angle="126.6" x="-0.5348" y="1" z="-0.8003" /> <scale x="0.1119" y="0.07631" z="0.1143" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.2" x="0" y="1" z="0" /> <translate x="15.24" y="-0.4589" z="0" /> <rotate angle="350.9" x="0.05271" y="1" z="0.09831" /> <scale x="0.05745" y="0.04896" z="0.06212" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="144.2" x="0" y="1" z="0" /> <translate x="15.99" y="0.1668" z="0" /> <rotate angle="32.14" x="-0.431" y="1" z="-0.9189" /> <scale x="0.07842" y="0.05805" z="0.07128" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="149.6" x="0" y="1" z="0" /> <translate x="16.05" y="-0.3916" z="0" /> <rotate angle="154.9" x="0.5888" y="1" z="0.3593" /> <scale x="0.05804" y="0.03928" z="0.05405" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.51" x="0" y="1" z="0" /> <translate x="16" y="-0.05359" z="0" /> <rotate angle="42.88" x="-0.4972" y="1" z="0.8617" /> <scale x="0.06121" y="0.045" z="0.09474" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="18.32" x="0" y="1" z="0" /> <translate x="15.72" y="0.5775" z="0" /> <rotate angle="114.7" x="-0.831" y="1" z="-0.5692" /> <scale x="0.0875" y="0.07208" z="0.1014" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="1.781" x="0" y="1" z="0" /> <translate x="15.44" y="-0.5399" z="0" /> <rotate angle="143.8" x="-0.8559" y="1" z="-0.8876" /> <scale x="0.04213" y="0.04677" z="0.0515" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.24" x="0" y="1" z="0" /> <translate x="16.13" y="-0.5088" z="0" /> <rotate angle="103.5" x="-0.1731" y="1" z="0.2197" /> <scale x="0.04529" y="0.04192" z="0.03172" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="264.9" x="0" y="1" z="0" /> <translate x="16.26" y="-0.2911" z="0" /> <rotate angle="210.8" x="0.3319" y="1" z="-0.03522" /> <scale x="0.09404" y="0.09364" z="0.09805" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177.2" x="0" y="1" z="0" /> <translate x="16.23" y="0.1279" z="0" /> <rotate angle="350.8" x="0.629" y="1" z="0.1082" /> <scale x="0.1221" y="0.06786" z="0.09365" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="109.5" x="0" y="1" z="0" /> <translate x="15.26" y="-0.3187" z="0" /> <rotate angle="36.74" x="0.3178" y="1" z="0.4201" /> <scale x="0.06736" y="0.06252" z="0.0824" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="70.31" x="0" y="1" z="0" /> <translate x="15.4" y="0.186" z="0" /> <rotate angle="212" x="0.2101" y="1" z="-0.9113" /> <scale x="0.0427" y="0.03779" z="0.04114" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="19.33" x="0" y="1" z="0" /> <translate x="15.91" y="0.4875" z="0" /> <rotate angle="275.3" x="-0.2144" y="1" z="-0.8294" /> <scale x="0.06856" y="0.05229" z="0.08714" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="99.75" x="0" y="1" z="0" /> <translate x="16.31" y="-0.2497" z="0" /> <rotate angle="8.491" x="-0.5907" y="1" z="0.7802" /> <scale x="0.1028" y="0.1044" z="0.1021" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="254" x="0" y="1" z="0" /> <translate x="15.07" y="-0.07945" z="0" /> <rotate angle="95.02" x="-0.937" y="1" z="0.1424" /> <scale x="0.05958" y="0.08071" z="0.08487" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="335.8" x="0" y="1" z="0" /> <translate x="16.34" y="0.3416" z="0" /> <rotate angle="112" x="0.1636" y="1" z="-0.1678" /> <scale x="0.1436" y="0.1016" z="0.08612" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.16" x="0" y="1" z="0" /> <translate x="15.03" y="0.3446" z="0" /> <rotate angle="226.5" x="-0.5339" y="1" z="0.8096" /> <scale x="0.06569" y="0.06348" z="0.05261" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.2" x="0" y="1" z="0" /> <translate x="16.8" y="-0.3882" z="0" /> <rotate angle="343.2" x="0.9394" y="1" z="0.9884" /> <scale x="0.07479" y="0.05425" z="0.06781" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="327" x="0" y="1" z="0" /> <translate x="15.88" y="-0.4078" z="0" /> <rotate angle="129.4" x="0.3811" y="1" z="-0.6719" /> <scale x="0.09857" y="0.07239" z="0.06857" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="92.14" x="0" y="1" z="0" /> <translate x="15.29" y="-0.6466" z="0" /> <rotate angle="181.4" x="0.4922" y="1" z="0.3741" /> <scale x="0.06176" y="0.04956" z="0.05915" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="158.9" x="0" y="1" z="0" /> <translate x="15.94" y="0.1811" z="0" /> <rotate angle="85.56" x="0.7491" y="1" z="0.564" /> <scale x="0.06486" y="0.06127" z="0.05994" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="335.6" x="0" y="1" z="0" /> <translate x="16.46" y="0.1873" z="0" /> <rotate angle="82.15" x="-0.03507" y="1" z="0.1783" /> <scale x="0.05714" y="0.05373" z="0.06814" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="3.977" x="0" y="1" z="0" /> <translate x="15.39" y="-0.02747" z="0" /> <rotate angle="30.68" x="0.484" y="1" z="0.5451" /> <scale x="0.08366" y="0.06508" z="0.07282" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="156.6" x="0" y="1" z="0" /> <translate x="16.44" y="-0.5181" z="0" /> <rotate angle="14.35" x="0.884" y="1" z="-0.09546" /> <scale x="0.1276" y="0.1057" z="0.1465" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280" x="0" y="1" z="0" /> <translate x="16.37" y="0.3789" z="0" /> <rotate angle="98.25" x="0.6194" y="1" z="0.2815" /> <scale x="0.0547" y="0.03532" z="0.04447" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.5" x="0" y="1" z="0" /> <translate x="16.38" y="0.2699" z="0" /> <rotate angle="221.8" x="0.9711" y="1" z="0.3902" /> <scale x="0.06695" y="0.04771" z="0.06573" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="167" x="0" y="1" z="0" /> <translate x="16.08" y="-0.262" z="0" /> <rotate angle="247.1" x="0.009624" y="1" z="-0.2101" /> <scale x="0.07967" y="0.06264" z="0.08642" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="253.9" x="0" y="1" z="0" /> <translate x="16.2" y="-0.1171" z="0" /> <rotate angle="16.18" x="0.5607" y="1" z="-0.1444" /> <scale x="0.1434" y="0.09411" z="0.1083" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="142" x="0" y="1" z="0" /> <translate x="15.01" y="-0.748" z="0" /> <rotate angle="214.5" x="-0.5012" y="1" z="0.349" /> <scale x="0.07444" y="0.05869" z="0.0712" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="210.4" x="0" y="1" z="0" /> <translate x="16.83" y="0.02233" z="0" /> <rotate angle="122.9" x="0.2996" y="1" z="-0.695" /> <scale x="0.07883" y="0.08313" z="0.09282" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="67.93" x="0" y="1" z="0" /> <translate x="16.67" y="-0.6132" z="0" /> <rotate angle="215" x="-0.2132" y="1" z="-0.231" /> <scale x="0.05828" y="0.04122" z="0.07008" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="76.05" x="0" y="1" z="0" /> <translate x="15.32" y="0.1438" z="0" /> <rotate angle="163" x="0.9762" y="1" z="-0.2293" /> <scale x="0.09063" y="0.06555" z="0.09514" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="145.2" x="0" y="1" z="0" /> <translate x="16.84" y="-0.07009" z="0" /> <rotate angle="230.5" x="-0.7882" y="1" z="-0.04714" /> <scale x="0.06333" y="0.05012" z="0.07457" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="62.36" x="0" y="1" z="0" /> <translate x="16.1" y="-0.3814" z="0" /> <rotate angle="137.7" x="-0.8423" y="1" z="-0.5764" /> <scale x="0.07807" y="0.06484" z="0.06694" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="223.8" x="0" y="1" z="0" /> <translate x="16.51" y="0.6162" z="0" /> <rotate angle="118.5" x="-0.2673" y="1" z="0.4435" /> <scale x="0.1124" y="0.09974" z="0.1349" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.4" x="0" y="1" z="0" /> <translate x="15.77" y="0.7319" z="0" /> <rotate angle="60.21" x="0.04884" y="1" z="0.4046" /> <scale x="0.06978" y="0.07145" z="0.07947" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="189.3" x="0" y="1" z="0" /> <translate x="15.9" y="-0.1769" z="0" /> <rotate angle="250.3" x="-0.2351" y="1" z="-0.2018" /> <scale x="0.1063" y="0.07743" z="0.1336" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="123.4" x="0" y="1" z="0" /> <translate x="15.39" y="-0.3207" z="0" /> <rotate angle="165.5" x="-0.7369" y="1" z="0.467" /> <scale x="0.1355" y="0.07917" z="0.1156" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.4" x="0" y="1" z="0" /> <translate x="16.88" y="0.6384" z="0" /> <rotate angle="247.4" x="-0.6489" y="1" z="0.4103" /> <scale x="0.04868" y="0.05874" z="0.04863" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="19.37" x="0" y="1" z="0" /> <translate x="15.07" y="-0.4061" z="0" /> <rotate angle="282.3" x="-0.5486" y="1" z="0.4119" /> <scale x="0.1192" y="0.09215" z="0.1516" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.8" x="0" y="1" z="0" /> <translate x="15.83" y="-0.09684" z="0" /> <rotate angle="136.4" x="0.1212" y="1" z="0.6225" /> <scale x="0.05808" y="0.04543" z="0.08233" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.2" x="0" y="1" z="0" /> <translate x="15.21" y="0.2318" z="0" /> <rotate angle="298.9" x="0.2836" y="1" z="-0.9375" /> <scale x="0.1583" y="0.1177" z="0.1129" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="135.9" x="0" y="1" z="0" /> <translate x="16.3" y="-0.8178" z="0" /> <rotate angle="326.8" x="-0.9951" y="1" z="0.5973" /> <scale x="0.1336" y="0.1103" z="0.1007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="31.63" x="0" y="1" z="0" /> <translate x="15.9" y="-0.2336" z="0" /> <rotate angle="80.47" x="-0.5095" y="1" z="0.5416" /> <scale x="0.05922" y="0.06811" z="0.09345" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="190.3" x="0" y="1" z="0" /> <translate x="14.94" y="-0.2927" z="0" /> <rotate angle="291.4" x="-0.2299" y="1" z="0.3322" /> <scale x="0.05664" y="0.0506" z="0.07988" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="9.955" x="0" y="1" z="0" /> <translate x="15.03" y="0.787" z="0" /> <rotate angle="307.2" x="-0.628" y="1" z="-0.8906" /> <scale x="0.07939" y="0.04822" z="0.05332" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="30.84" x="0" y="1" z="0" /> <translate x="15.06" y="-0.103" z="0" /> <rotate angle="208.7" x="-0.7817" y="1" z="0.2482" /> <scale x="0.08635" y="0.07987" z="0.08912" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.09027" x="0" y="1" z="0" /> <translate x="16.75" y="0.4486" z="0" /> <rotate angle="95.23" x="0.2819" y="1" z="0.5586" /> <scale x="0.06075" y="0.03974" z="0.05688" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="304" x="0" y="1" z="0" /> <translate x="16.85" y="-0.4247" z="0" /> <rotate angle="20.03" x="0.4947" y="1" z="-0.3543" /> <scale x="0.06252" y="0.05753" z="0.09196" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="215.2" x="0" y="1" z="0" /> <translate x="15.43" y="0.1225" z="0" /> <rotate angle="1.668" x="-0.8038" y="1" z="0.8155" /> <scale x="0.1045" y="0.0758" z="0.1014" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="29.66" x="0" y="1" z="0" /> <translate x="15.69" y="-0.04605" z="0" /> <rotate angle="211" x="0.2076" y="1" z="-0.822" /> <scale x="0.102" y="0.1219" z="0.1189" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.2" x="0" y="1" z="0" /> <translate x="16.4" y="-0.08326" z="0" /> <rotate angle="147.3" x="0.01838" y="1" z="-0.9188" /> <scale x="0.1267" y="0.09686" z="0.08627" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="275.7" x="0" y="1" z="0" /> <translate x="15.1" y="-0.2537" z="0" /> <rotate angle="218.3" x="0.1286" y="1" z="0.7451" /> <scale x="0.06951" y="0.04636" z="0.0623" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.78" x="0" y="1" z="0" /> <translate x="15.66" y="-0.1084" z="0" /> <rotate angle="83.94" x="-0.4617" y="1" z="0.8346" /> <scale x="0.06316" y="0.04524" z="0.07478" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="259.6" x="0" y="1" z="0" /> <translate x="15.76" y="-0.3987" z="0" /> <rotate angle="26.6" x="0.8284" y="1" z="0.7236" /> <scale x="0.06048" y="0.03687" z="0.06318" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="8.785" x="0" y="1" z="0" /> <translate x="15.22" y="0.4067" z="0" /> <rotate angle="208.8" x="-0.506" y="1" z="0.3756" /> <scale x="0.1457" y="0.08766" z="0.1444" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="149.3" x="0" y="1" z="0" /> <translate x="15.18" y="0.3304" z="0" /> <rotate angle="92.72" x="0.05289" y="1" z="0.901" /> <scale x="0.05923" y="0.05408" z="0.05715" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="34.2" x="0" y="1" z="0" /> <translate x="15.4" y="-0.4478" z="0" /> <rotate angle="231.1" x="-0.7237" y="1" z="-0.586" /> <scale x="0.1078" y="0.08323" z="0.05886" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="48.83" x="0" y="1" z="0" /> <translate x="15.9" y="0.9085" z="0" /> <rotate angle="324.3" x="-0.453" y="1" z="0.9571" /> <scale x="0.09051" y="0.06396" z="0.05439" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="47.59" x="0" y="1" z="0" /> <translate x="16.7" y="-0.03682" z="0" /> <rotate angle="273.4" x="0.1125" y="1" z="0.9605" /> <scale x="0.08694" y="0.05799" z="0.08555" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="192.4" x="0" y="1" z="0" /> <translate x="16.71" y="0.3819" z="0" /> <rotate angle="292.6" x="-0.4886" y="1" z="-0.2568" /> <scale x="0.1156" y="0.06902" z="0.09189" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="304.7" x="0" y="1" z="0" /> <translate x="16.2" y="0.4256" z="0" /> <rotate angle="85.57" x="-0.228" y="1" z="-0.7252" /> <scale x="0.05963" y="0.07611" z="0.07977" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="302.7" x="0" y="1" z="0" /> <translate x="16.49" y="0.5121" z="0" /> <rotate angle="123.2" x="-0.7017" y="1" z="-0.6585" /> <scale x="0.05198" y="0.05441" z="0.03819" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="99.02" x="0" y="1" z="0" /> <translate x="16.14" y="-0.1115" z="0" /> <rotate angle="36.43" x="0.04949" y="1" z="-0.3016" /> <scale x="0.05621" y="0.03556" z="0.03702" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="180.4" x="0" y="1" z="0" /> <translate x="15.12" y="-0.2549" z="0" /> <rotate angle="46.51" x="0.2627" y="1" z="-0.8344" /> <scale x="0.04762" y="0.04455" z="0.05015" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.12" x="0" y="1" z="0" /> <translate x="14.92" y="0.3279" z="0" /> <rotate angle="322.2" x="-0.7096" y="1" z="0.3488" /> <scale x="0.07077" y="0.06243" z="0.06776" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.2" x="0" y="1" z="0" /> <translate x="15.8" y="-0.2736" z="0" /> <rotate angle="50.66" x="-0.038" y="1" z="-0.6331" /> <scale x="0.1263" y="0.07174" z="0.1276" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.4" x="0" y="1" z="0" /> <translate x="16.21" y="-0.1563" z="0" /> <rotate angle="329.2" x="0.104" y="1" z="0.2389" /> <scale x="0.0949" y="0.06592" z="0.1028" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="275.6" x="0" y="1" z="0" /> <translate x="16.18" y="0.8259" z="0" /> <rotate angle="255.9" x="0.1609" y="1" z="0.7242" /> <scale x="0.1261" y="0.06992" z="0.09144" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="278.7" x="0" y="1" z="0" /> <translate x="15.56" y="-0.2751" z="0" /> <rotate angle="99.25" x="-0.1976" y="1" z="0.3081" /> <scale x="0.06066" y="0.03571" z="0.05525" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="228.1" x="0" y="1" z="0" /> <translate x="16.13" y="0.6885" z="0" /> <rotate angle="319.8" x="0.4922" y="1" z="0.2692" /> <scale x="0.1287" y="0.0874" z="0.1125" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="14.38" x="0" y="1" z="0" /> <translate x="14.95" y="0.2752" z="0" /> <rotate angle="158.9" x="0.6825" y="1" z="0.511" /> <scale x="0.1263" y="0.07887" z="0.08637" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="46.98" x="0" y="1" z="0" /> <translate x="15.3" y="0.1518" z="0" /> <rotate angle="149.5" x="-0.7203" y="1" z="0.7585" /> <scale x="0.07717" y="0.04785" z="0.05105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="8.333" x="0" y="1" z="0" /> <translate x="15.73" y="0.5587" z="0" /> <rotate angle="309.2" x="-0.1586" y="1" z="0.7462" /> <scale x="0.05356" y="0.05102" z="0.09582" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="327" x="0" y="1" z="0" /> <translate x="16.61" y="-0.0675" z="0" /> <rotate angle="64.87" x="0.7969" y="1" z="0.5101" /> <scale x="0.0972" y="0.07232" z="0.1105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="159.3" x="0" y="1" z="0" /> <translate x="16.6" y="-0.4478" z="0" /> <rotate angle="87.3" x="0.6948" y="1" z="0.3147" /> <scale x="0.06147" y="0.05463" z="0.0843" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="331.2" x="0" y="1" z="0" /> <translate x="15.5" y="-0.3788" z="0" /> <rotate angle="198.9" x="-0.6154" y="1" z="0.03688" /> <scale x="0.1338" y="0.1119" z="0.1292" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="351.7" x="0" y="1" z="0" /> <translate x="16.79" y="-0.6277" z="0" /> <rotate angle="65.51" x="0.5313" y="1" z="-0.6076" /> <scale x="0.03863" y="0.03047" z="0.05277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="122.4" x="0" y="1" z="0" /> <translate x="16.84" y="0.326" z="0" /> <rotate angle="92.7" x="0.9146" y="1" z="-0.3421" /> <scale x="0.07467" y="0.04058" z="0.07161" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241" x="0" y="1" z="0" /> <translate x="14.96" y="0.3274" z="0" /> <rotate angle="21.69" x="0.4873" y="1" z="-0.2384" /> <scale x="0.1345" y="0.1203" z="0.1428" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.26" x="0" y="1" z="0" /> <translate x="16.68" y="-0.1672" z="0" /> <rotate angle="17.41" x="-0.6556" y="1" z="0.4953" /> <scale x="0.05063" y="0.02899" z="0.0392" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="96.3" x="0" y="1" z="0" /> <translate x="16.87" y="-0.278" z="0" /> <rotate angle="217.8" x="-0.7202" y="1" z="0.6573" /> <scale x="0.07682" y="0.05825" z="0.07074" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.1" x="0" y="1" z="0" /> <translate x="15.96" y="0.05705" z="0" /> <rotate angle="189.1" x="-0.9308" y="1" z="0.5792" /> <scale x="0.08089" y="0.04582" z="0.05473" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.6" x="0" y="1" z="0" /> <translate x="15.51" y="0.1371" z="0" /> <rotate angle="75.82" x="0.9084" y="1" z="0.2817" /> <scale x="0.05292" y="0.03943" z="0.04944" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.44" x="0" y="1" z="0" /> <translate x="16.86" y="-0.07126" z="0" /> <rotate angle="76.85" x="0.5845" y="1" z="-0.9725" /> <scale x="0.1271" y="0.1027" z="0.08611" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="69.76" x="0" y="1" z="0" /> <translate x="15.04" y="-0.2116" z="0" /> <rotate angle="281.6" x="0.8267" y="1" z="0.9435" /> <scale x="0.07236" y="0.08447" z="0.08977" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="69.02" x="0" y="1" z="0" /> <translate x="15.63" y="0.08577" z="0" /> <rotate angle="260.3" x="-0.4332" y="1" z="-0.1558" /> <scale x="0.1122" y="0.1058" z="0.1062" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="260.3" x="0" y="1" z="0" /> <translate x="16.56" y="-0.3028" z="0" /> <rotate angle="242.6" x="0.4342" y="1" z="0.6153" /> <scale x="0.04229" y="0.03603" z="0.06105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="84.18" x="0" y="1" z="0" /> <translate x="15.89" y="0.326" z="0" /> <rotate angle="159.1" x="0.368" y="1" z="-0.5566" /> <scale x="0.08055" y="0.08636" z="0.07784" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238.9" x="0" y="1" z="0" /> <translate x="15.7" y="0.0101" z="0" /> <rotate angle="244.7" x="0.7258" y="1" z="0.3313" /> <scale x="0.03386" y="0.03819" z="0.05294" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.3" x="0" y="1" z="0" /> <translate x="16.58" y="-0.3559" z="0" /> <rotate angle="141" x="-0.4154" y="1" z="0.1257" /> <scale x="0.0459" y="0.03459" z="0.04181" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="298.2" x="0" y="1" z="0" /> <translate x="15.44" y="-0.2431" z="0" /> <rotate angle="71.09" x="-0.8704" y="1" z="-0.5594" /> <scale x="0.1446" y="0.08156" z="0.127" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="73.52" x="0" y="1" z="0" /> <translate x="14.91" y="0.6269" z="0" /> <rotate angle="308.7" x="-0.2507" y="1" z="-0.3095" /> <scale x="0.1436" y="0.07418" z="0.08417" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="252.2" x="0" y="1" z="0" /> <translate x="15.96" y="0.1017" z="0" /> <rotate angle="326" x="-0.9233" y="1" z="-0.5534" /> <scale x="0.05502" y="0.04499" z="0.0785" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="188.9" x="0" y="1" z="0" /> <translate x="15.43" y="-0.4122" z="0" /> <rotate angle="49.8" x="0.07593" y="1" z="0.6212" /> <scale x="0.0491" y="0.04893" z="0.07564" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.4" x="0" y="1" z="0" /> <translate x="15.59" y="0.02802" z="0" /> <rotate angle="174.2" x="-0.09934" y="1" z="0.6809" /> <scale x="0.1444" y="0.1234" z="0.1087" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="223.1" x="0" y="1" z="0" /> <translate x="16" y="-0.7336" z="0" /> <rotate angle="34.46" x="0.9531" y="1" z="0.1104" /> <scale x="0.0559" y="0.04813" z="0.06075" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="287.2" x="0" y="1" z="0" /> <translate x="15.81" y="-0.06778" z="0" /> <rotate angle="146.1" x="0.4847" y="1" z="0.737" /> <scale x="0.07259" y="0.08312" z="0.08277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="359.1" x="0" y="1" z="0" /> <translate x="15.86" y="-0.5814" z="0" /> <rotate angle="92.7" x="0.5452" y="1" z="-0.3017" /> <scale x="0.06428" y="0.0619" z="0.06913" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="225.1" x="0" y="1" z="0" /> <translate x="15.51" y="0.3009" z="0" /> <rotate angle="219.6" x="-0.6514" y="1" z="0.002917" /> <scale x="0.05876" y="0.04575" z="0.05646" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="299.9" x="0" y="1" z="0" /> <translate x="16.47" y="-0.4159" z="0" /> <rotate angle="91.27" x="-0.2005" y="1" z="0.4005" /> <scale x="0.04058" y="0.05194" z="0.03935" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="250.9" x="0" y="1" z="0" /> <translate x="16.63" y="-0.2671" z="0" /> <rotate angle="118.8" x="-0.7945" y="1" z="0.9223" /> <scale x="0.1067" y="0.08653" z="0.09565" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="207" x="0" y="1" z="0" /> <translate x="15.88" y="0.722" z="0" /> <rotate angle="49.36" x="0.06993" y="1" z="-0.4315" /> <scale x="0.07208" y="0.04231" z="0.0535" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.8" x="0" y="1" z="0" /> <translate x="16.33" y="0.2726" z="0" /> <rotate angle="160.9" x="-0.2632" y="1" z="-0.6702" /> <scale x="0.047" y="0.04864" z="0.0567" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="44.16" x="0" y="1" z="0" /> <translate x="16.35" y="-0.355" z="0" /> <rotate angle="191.8" x="-0.08385" y="1" z="-0.4775" /> <scale x="0.09825" y="0.06615" z="0.1217" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="135.7" x="0" y="1" z="0" /> <translate x="16.86" y="-0.3989" z="0" /> <rotate angle="97.85" x="-0.5318" y="1" z="-0.3927" /> <scale x="0.09052" y="0.04974" z="0.08111" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="142.7" x="0" y="1" z="0" /> <translate x="16.19" y="-0.5811" z="0" /> <rotate angle="142.1" x="-0.4855" y="1" z="0.789" /> <scale x="0.06545" y="0.04179" z="0.06342" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="229.2" x="0" y="1" z="0" /> <translate x="16.34" y="0.3822" z="0" /> <rotate angle="348.8" x="-0.3011" y="1" z="-0.4042" /> <scale x="0.09802" y="0.08551" z="0.0996" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="318" x="0" y="1" z="0" /> <translate x="16.57" y="0.2863" z="0" /> <rotate angle="61.89" x="-0.3947" y="1" z="-0.1647" /> <scale x="0.09795" y="0.05259" z="0.06177" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="137.9" x="0" y="1" z="0" /> <translate x="15.82" y="-0.2411" z="0" /> <rotate angle="173.3" x="0.8103" y="1" z="0.3065" /> <scale x="0.03908" y="0.03468" z="0.03163" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="340.6" x="0" y="1" z="0" /> <translate x="16.62" y="-0.07228" z="0" /> <rotate angle="47.38" x="0.518" y="1" z="0.07804" /> <scale x="0.04743" y="0.0425" z="0.04078" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="168.5" x="0" y="1" z="0" /> <translate x="15.15" y="0.002768" z="0" /> <rotate angle="27.29" x="0.6621" y="1" z="-0.3573" /> <scale x="0.09382" y="0.07944" z="0.1115" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="149.6" x="0" y="1" z="0" /> <translate x="15.59" y="0.1335" z="0" /> <rotate angle="18.31" x="-0.2388" y="1" z="-0.09863" /> <scale x="0.0457" y="0.03061" z="0.03294" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.2468" x="0" y="1" z="0" /> <translate x="15.17" y="-0.3532" z="0" /> <rotate angle="343.5" x="0.3828" y="1" z="-0.2254" /> <scale x="0.1243" y="0.1202" z="0.1242" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="18.06" x="0" y="1" z="0" /> <translate x="15.19" y="0.1355" z="0" /> <rotate angle="89.41" x="0.9939" y="1" z="0.0682" /> <scale x="0.05327" y="0.05715" z="0.08398" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="74.91" x="0" y="1" z="0" /> <translate x="15.26" y="-0.4975" z="0" /> <rotate angle="51.5" x="-0.5831" y="1" z="-0.5488" /> <scale x="0.1308" y="0.07089" z="0.08769" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="150.3" x="0" y="1" z="0" /> <translate x="15.38" y="-0.1348" z="0" /> <rotate angle="32.56" x="-0.9903" y="1" z="0.3481" /> <scale x="0.06085" y="0.04271" z="0.04674" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.7" x="0" y="1" z="0" /> <translate x="15.86" y="-0.2214" z="0" /> <rotate angle="153.8" x="-0.3581" y="1" z="-0.8926" /> <scale x="0.1283" y="0.08671" z="0.113" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="56.3" x="0" y="1" z="0" /> <translate x="15.19" y="0.08203" z="0" /> <rotate angle="249.6" x="-0.005655" y="1" z="0.4822" /> <scale x="0.05266" y="0.03348" z="0.04955" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.8" x="0" y="1" z="0" /> <translate x="15.79" y="0.3028" z="0" /> <rotate angle="104.7" x="-0.8327" y="1" z="-0.64" /> <scale x="0.04288" y="0.05185" z="0.05441" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="321" x="0" y="1" z="0" /> <translate x="15.84" y="0.387" z="0" /> <rotate angle="215.4" x="0.873" y="1" z="-0.06851" /> <scale x="0.05209" y="0.05951" z="0.05249" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="152.9" x="0" y="1" z="0" /> <translate x="16.81" y="-0.5531" z="0" /> <rotate angle="17.3" x="-0.9568" y="1" z="0.8462" /> <scale x="0.1478" y="0.1039" z="0.09819" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.4" x="0" y="1" z="0" /> <translate x="16.67" y="0.2485" z="0" /> <rotate angle="358.4" x="0.8794" y="1" z="-0.2953" /> <scale x="0.11" y="0.08551" z="0.1099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="173.5" x="0" y="1" z="0" /> <translate x="16.55" y="-0.06778" z="0" /> <rotate angle="184.6" x="0.868" y="1" z="0.2263" /> <scale x="0.1392" y="0.0837" z="0.09431" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="313.9" x="0" y="1" z="0" /> <translate x="15.29" y="-0.7803" z="0" /> <rotate angle="248.2" x="0.3837" y="1" z="-0.121" /> <scale x="0.1075" y="0.08434" z="0.08823" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="187.3" x="0" y="1" z="0" /> <translate x="16.52" y="-0.03567" z="0" /> <rotate angle="198.3" x="0.7036" y="1" z="-0.5192" /> <scale x="0.1542" y="0.08915" z="0.132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="168.1" x="0" y="1" z="0" /> <translate x="15.41" y="0.1808" z="0" /> <rotate angle="279.1" x="-0.3121" y="1" z="-0.8412" /> <scale x="0.03104" y="0.02664" z="0.04279" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="210.8" x="0" y="1" z="0" /> <translate x="16.13" y="-0.5205" z="0" /> <rotate angle="292.6" x="-0.2367" y="1" z="0.427" /> <scale x="0.0679" y="0.05816" z="0.06609" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.7" x="0" y="1" z="0" /> <translate x="15.36" y="-0.09651" z="0" /> <rotate angle="35.7" x="-0.6215" y="1" z="-0.227" /> <scale x="0.1472" y="0.07786" z="0.1007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="258.5" x="0" y="1" z="0" /> <translate x="16.73" y="0.5125" z="0" /> <rotate angle="100.6" x="0.1491" y="1" z="0.003335" /> <scale x="0.07336" y="0.06993" z="0.07325" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="61.94" x="0" y="1" z="0" /> <translate x="15.45" y="0.3923" z="0" /> <rotate angle="5.415" x="0.3077" y="1" z="0.9124" /> <scale x="0.08409" y="0.06774" z="0.1089" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="228.7" x="0" y="1" z="0" /> <translate x="15" y="-0.2999" z="0" /> <rotate angle="234.5" x="0.3501" y="1" z="-0.4242" /> <scale x="0.0504" y="0.02901" z="0.04103" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="245.6" x="0" y="1" z="0" /> <translate x="16.73" y="-0.3447" z="0" /> <rotate angle="281.4" x="0.9133" y="1" z="-0.4994" /> <scale x="0.1245" y="0.08897" z="0.1278" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="242.3" x="0" y="1" z="0" /> <translate x="15.32" y="0.06965" z="0" /> <rotate angle="111.2" x="0.8536" y="1" z="0.9638" /> <scale x="0.04576" y="0.04947" z="0.04434" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="272.7" x="0" y="1" z="0" /> <translate x="15.6" y="0.05725" z="0" /> <rotate angle="309.3" x="-0.1065" y="1" z="0.7024" /> <scale x="0.03019" y="0.03002" z="0.03456" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175.6" x="0" y="1" z="0" /> <translate x="15.64" y="-0.1154" z="0" /> <rotate angle="349.8" x="0.8634" y="1" z="-0.8044" /> <scale x="0.05139" y="0.05516" z="0.08964" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="159.2" x="0" y="1" z="0" /> <translate x="16.57" y="0.07292" z="0" /> <rotate angle="355.8" x="-0.8989" y="1" z="0.4055" /> <scale x="0.04392" y="0.05244" z="0.06599" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="285.7" x="0" y="1" z="0" /> <translate x="15.26" y="0.1059" z="0" /> <rotate angle="67.36" x="0.3173" y="1" z="-0.6582" /> <scale x="0.06069" y="0.04317" z="0.03494" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="157" x="0" y="1" z="0" /> <translate x="15.2" y="0.338" z="0" /> <rotate angle="25.94" x="0.1052" y="1" z="-0.6694" /> <scale x="0.1073" y="0.05343" z="0.08109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="119.2" x="0" y="1" z="0" /> <translate x="16.84" y="0.2193" z="0" /> <rotate angle="246.5" x="0.9405" y="1" z="-0.8214" /> <scale x="0.1084" y="0.08292" z="0.08082" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="302" x="0" y="1" z="0" /> <translate x="15.59" y="0.1541" z="0" /> <rotate angle="73.65" x="0.01359" y="1" z="0.9801" /> <scale x="0.0933" y="0.07915" z="0.1166" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="9.243" x="0" y="1" z="0" /> <translate x="15.76" y="0.4869" z="0" /> <rotate angle="169.1" x="0.117" y="1" z="0.3985" /> <scale x="0.04655" y="0.04861" z="0.07381" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="309.2" x="0" y="1" z="0" /> <translate x="16.83" y="-0.1091" z="0" /> <rotate angle="284.1" x="-0.7635" y="1" z="-0.7362" /> <scale x="0.1302" y="0.1168" z="0.09653" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.6" x="0" y="1" z="0" /> <translate x="15.62" y="0.1895" z="0" /> <rotate angle="208.3" x="-0.1783" y="1" z="-0.2344" /> <scale x="0.08469" y="0.07545" z="0.07411" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.39" x="0" y="1" z="0" /> <translate x="14.91" y="-0.02028" z="0" /> <rotate angle="68.07" x="-0.5148" y="1" z="0.9955" /> <scale x="0.1244" y="0.08688" z="0.1059" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.5" x="0" y="1" z="0" /> <translate x="15.71" y="0.5604" z="0" /> <rotate angle="154.9" x="0.7968" y="1" z="0.782" /> <scale x="0.08777" y="0.06326" z="0.08381" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="103.8" x="0" y="1" z="0" /> <translate x="15.81" y="0.1509" z="0" /> <rotate angle="165.6" x="-0.9714" y="1" z="-0.6966" /> <scale x="0.05167" y="0.03161" z="0.05103" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="180" x="0" y="1" z="0" /> <translate x="15.85" y="0.8515" z="0" /> <rotate angle="37.34" x="0.199" y="1" z="-0.56" /> <scale x="0.0493" y="0.04911" z="0.06116" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.4" x="0" y="1" z="0" /> <translate x="16.32" y="0.4091" z="0" /> <rotate angle="238.5" x="-0.5514" y="1" z="0.6269" /> <scale x="0.1204" y="0.08528" z="0.1171" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="272.1" x="0" y="1" z="0" /> <translate x="15.87" y="0.03683" z="0" /> <rotate angle="195.3" x="0.594" y="1" z="-0.6657" /> <scale x="0.08991" y="0.1187" z="0.1127" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178.6" x="0" y="1" z="0" /> <translate x="14.93" y="0.8523" z="0" /> <rotate angle="182.5" x="0.7104" y="1" z="-0.4557" /> <scale x="0.05713" y="0.03873" z="0.07525" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="166.8" x="0" y="1" z="0" /> <translate x="15.39" y="0.1977" z="0" /> <rotate angle="111.6" x="0.9048" y="1" z="-0.961" /> <scale x="0.1046" y="0.07719" z="0.09778" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="59.95" x="0" y="1" z="0" /> <translate x="16.23" y="0.6689" z="0" /> <rotate angle="233" x="0.235" y="1" z="0.759" /> <scale x="0.07871" y="0.04866" z="0.06482" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="323.5" x="0" y="1" z="0" /> <translate x="15.53" y="-0.1149" z="0" /> <rotate angle="229.6" x="-0.3991" y="1" z="0.9891" /> <scale x="0.107" y="0.1051" z="0.09561" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="239.4" x="0" y="1" z="0" /> <translate x="15.67" y="0.1685" z="0" /> <rotate angle="41.91" x="0.9996" y="1" z="-0.8006" /> <scale x="0.1168" y="0.06506" z="0.1046" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="228.8" x="0" y="1" z="0" /> <translate x="15.99" y="-0.04102" z="0" /> <rotate angle="94.8" x="-0.6924" y="1" z="-0.3484" /> <scale x="0.06463" y="0.04253" z="0.0549" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.49" x="0" y="1" z="0" /> <translate x="15.3" y="-0.3482" z="0" /> <rotate angle="247.4" x="-0.3712" y="1" z="-0.5866" /> <scale x="0.08513" y="0.07401" z="0.1099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.05" x="0" y="1" z="0" /> <translate x="15.63" y="0.008757" z="0" /> <rotate angle="268.3" x="-0.5859" y="1" z="-0.9228" /> <scale x="0.08734" y="0.0516" z="0.06704" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="350" x="0" y="1" z="0" /> <translate x="16.73" y="-0.1152" z="0" /> <rotate angle="256.4" x="-0.2012" y="1" z="0.6799" /> <scale x="0.06725" y="0.07445" z="0.1002" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="337.1" x="0" y="1" z="0" /> <translate x="15.27" y="0.2615" z="0" /> <rotate angle="147.5" x="0.4821" y="1" z="-0.4137" /> <scale x="0.08048" y="0.0996" z="0.1179" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.89" x="0" y="1" z="0" /> <translate x="15.93" y="0.3442" z="0" /> <rotate angle="200.9" x="0.01857" y="1" z="0.8072" /> <scale x="0.1222" y="0.08248" z="0.09659" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="61.73" x="0" y="1" z="0" /> <translate x="15.83" y="0.1761" z="0" /> <rotate angle="195.4" x="-0.612" y="1" z="-0.3589" /> <scale x="0.07436" y="0.05416" z="0.07468" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="189.7" x="0" y="1" z="0" /> <translate x="16.78" y="-0.3208" z="0" /> <rotate angle="170.7" x="0.2322" y="1" z="-0.2974" /> <scale x="0.04356" y="0.03179" z="0.03316" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="264.7" x="0" y="1" z="0" /> <translate x="16.16" y="0.03513" z="0" /> <rotate angle="200.5" x="-0.5415" y="1" z="-0.3113" /> <scale x="0.0333" y="0.03698" z="0.04853" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="258.4" x="0" y="1" z="0" /> <translate x="15.69" y="-0.2479" z="0" /> <rotate angle="289.1" x="0.9739" y="1" z="0.8846" /> <scale x="0.09541" y="0.05807" z="0.1114" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="252.8" x="0" y="1" z="0" /> <translate x="15.83" y="-0.04561" z="0" /> <rotate angle="42.09" x="0.211" y="1" z="0.4211" /> <scale x="0.07172" y="0.04906" z="0.05712" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277" x="0" y="1" z="0" /> <translate x="15.2" y="0.1393" z="0" /> <rotate angle="94.12" x="0.1247" y="1" z="0.5324" /> <scale x="0.06364" y="0.05016" z="0.05572" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="124.2" x="0" y="1" z="0" /> <translate x="16.2" y="0.4786" z="0" /> <rotate angle="196.2" x="0.7797" y="1" z="0.2053" /> <scale x="0.1172" y="0.08569" z="0.1037" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.1" x="0" y="1" z="0" /> <translate x="15.52" y="0.3491" z="0" /> <rotate angle="120" x="-0.6166" y="1" z="0.1544" /> <scale x="0.07693" y="0.04132" z="0.07427" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116" x="0" y="1" z="0" /> <translate x="16.89" y="0.2793" z="0" /> <rotate angle="177.7" x="0.05554" y="1" z="-0.3682" /> <scale x="0.0727" y="0.0692" z="0.07332" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="242.2" x="0" y="1" z="0" /> <translate x="15.79" y="0.224" z="0" /> <rotate angle="10.21" x="0.903" y="1" z="0.07103" /> <scale x="0.07581" y="0.03872" z="0.05323" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="302.9" x="0" y="1" z="0" /> <translate x="16.88" y="-0.4778" z="0" /> <rotate angle="285.5" x="-0.2305" y="1" z="0.7802" /> <scale x="0.05981" y="0.02934" z="0.05405" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="276" x="0" y="1" z="0" /> <translate x="15.89" y="-0.03982" z="0" /> <rotate angle="191" x="-0.8412" y="1" z="-0.3961" /> <scale x="0.04802" y="0.03795" z="0.03807" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="240.9" x="0" y="1" z="0" /> <translate x="15.2" y="0.2023" z="0" /> <rotate angle="335.3" x="0.8365" y="1" z="0.9295" /> <scale x="0.06793" y="0.08296" z="0.07199" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.6" x="0" y="1" z="0" /> <translate x="16.26" y="0.8472" z="0" /> <rotate angle="125.2" x="0.8744" y="1" z="0.5781" /> <scale x="0.07388" y="0.06704" z="0.07809" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="117.4" x="0" y="1" z="0" /> <translate x="16.52" y="0.3983" z="0" /> <rotate angle="331" x="0.3153" y="1" z="0.9913" /> <scale x="0.04205" y="0.03095" z="0.03052" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.4" x="0" y="1" z="0" /> <translate x="16.14" y="0.277" z="0" /> <rotate angle="128.9" x="-0.9766" y="1" z="-0.5627" /> <scale x="0.125" y="0.1032" z="0.1178" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="67.05" x="0" y="1" z="0" /> <translate x="15.08" y="0.2858" z="0" /> <rotate angle="299" x="-0.5807" y="1" z="0.6991" /> <scale x="0.05175" y="0.04479" z="0.0502" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="137.1" x="0" y="1" z="0" /> <translate x="16.61" y="0.02253" z="0" /> <rotate angle="284.1" x="0.9661" y="1" z="0.3092" /> <scale x="0.07291" y="0.06148" z="0.09929" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126.2" x="0" y="1" z="0" /> <translate x="15.84" y="0.2942" z="0" /> <rotate angle="346.1" x="-0.04432" y="1" z="-0.1076" /> <scale x="0.09786" y="0.08966" z="0.09645" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="10.41" x="0" y="1" z="0" /> <translate x="15.55" y="-0.0531" z="0" /> <rotate angle="329.6" x="-0.7712" y="1" z="0.1757" /> <scale x="0.06123" y="0.05625" z="0.09789" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175.1" x="0" y="1" z="0" /> <translate x="15.01" y="0.00577" z="0" /> <rotate angle="23.78" x="0.226" y="1" z="0.2228" /> <scale x="0.06814" y="0.05142" z="0.06956" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="68.27" x="0" y="1" z="0" /> <translate x="16.03" y="0.6748" z="0" /> <rotate angle="254.4" x="-0.2546" y="1" z="0.1103" /> <scale x="0.09669" y="0.08594" z="0.09286" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="264.2" x="0" y="1" z="0" /> <translate x="16.07" y="-0.2966" z="0" /> <rotate angle="160.5" x="-0.1181" y="1" z="-0.2423" /> <scale x="0.08772" y="0.06976" z="0.103" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="104.6" x="0" y="1" z="0" /> <translate x="16.15" y="0.166" z="0" /> <rotate angle="144" x="-0.979" y="1" z="-0.2733" /> <scale x="0.1003" y="0.08418" z="0.1081" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="187.6" x="0" y="1" z="0" /> <translate x="16.16" y="-0.1599" z="0" /> <rotate angle="286" x="-0.7409" y="1" z="0.7704" /> <scale x="0.1351" y="0.1063" z="0.1123" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.3" x="0" y="1" z="0" /> <translate x="15.81" y="-0.1558" z="0" /> <rotate angle="81.43" x="-0.5451" y="1" z="0.9965" /> <scale x="0.1001" y="0.08107" z="0.137" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="190.5" x="0" y="1" z="0" /> <translate x="15.49" y="-0.4093" z="0" /> <rotate angle="351.5" x="0.4697" y="1" z="-0.2807" /> <scale x="0.06083" y="0.05104" z="0.05687" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="39.19" x="0" y="1" z="0" /> <translate x="16.85" y="0.1204" z="0" /> <rotate angle="156.8" x="-0.9833" y="1" z="0.1523" /> <scale x="0.1219" y="0.1175" z="0.114" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="85.93" x="0" y="1" z="0" /> <translate x="16.66" y="-0.09974" z="0" /> <rotate angle="257.1" x="0.8667" y="1" z="0.1502" /> <scale x="0.07396" y="0.04411" z="0.07121" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="129.7" x="0" y="1" z="0" /> <translate x="15.43" y="0.01553" z="0" /> <rotate angle="180.7" x="0.01526" y="1" z="-0.6836" /> <scale x="0.05957" y="0.06218" z="0.04712" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="249.6" x="0" y="1" z="0" /> <translate x="15.31" y="0.1626" z="0" /> <rotate angle="33.98" x="-0.6992" y="1" z="-0.5916" /> <scale x="0.08569" y="0.1017" z="0.09483" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="47.55" x="0" y="1" z="0" /> <translate x="15.53" y="0.3334" z="0" /> <rotate angle="313.2" x="-0.3458" y="1" z="-0.6507" /> <scale x="0.08689" y="0.04749" z="0.05677" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="66.11" x="0" y="1" z="0" /> <translate x="16.39" y="-0.06213" z="0" /> <rotate angle="73.38" x="-0.3703" y="1" z="-0.3217" /> <scale x="0.1202" y="0.1132" z="0.125" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="90.13" x="0" y="1" z="0" /> <translate x="16.49" y="0.291" z="0" /> <rotate angle="234.8" x="-0.6155" y="1" z="-0.5935" /> <scale x="0.0764" y="0.1046" z="0.1134" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.6" x="0" y="1" z="0" /> <translate x="16.85" y="0.1869" z="0" /> <rotate angle="214.8" x="-0.8096" y="1" z="0.6816" /> <scale x="0.04921" y="0.02811" z="0.03085" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.9" x="0" y="1" z="0" /> <translate x="15.47" y="0.2578" z="0" /> <rotate angle="136.1" x="-0.6701" y="1" z="-0.838" /> <scale x="0.07765" y="0.09474" z="0.08317" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="192.5" x="0" y="1" z="0" /> <translate x="15.5" y="0.3314" z="0" /> <rotate angle="232.8" x="-0.3349" y="1" z="-0.06201" /> <scale x="0.1516" y="0.1086" z="0.1229" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.2" x="0" y="1" z="0" /> <translate x="15.74" y="-0.6431" z="0" /> <rotate angle="26.78" x="-0.5547" y="1" z="-0.0002639" /> <scale x="0.1473" y="0.1217" z="0.1139" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="275.3" x="0" y="1" z="0" /> <translate x="16.37" y="0.2335" z="0" /> <rotate angle="173.6" x="-0.3403" y="1" z="0.7396" /> <scale x="0.1428" y="0.08803" z="0.0897" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="326" x="0" y="1" z="0" /> <translate x="15.98" y="0.08426" z="0" /> <rotate angle="205.6" x="0.9738" y="1" z="-0.7023" /> <scale x="0.08376" y="0.08515" z="0.1023" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277" x="0" y="1" z="0" /> <translate x="16" y="-0.5575" z="0" /> <rotate angle="63.27" x="0.7969" y="1" z="0.9738" /> <scale x="0.0535" y="0.05739" z="0.0842" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="69.85" x="0" y="1" z="0" /> <translate x="16" y="-0.3152" z="0" /> <rotate angle="342.5" x="-0.002895" y="1" z="-0.001586" /> <scale x="0.04367" y="0.04957" z="0.06111" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.18" x="0" y="1" z="0" /> <translate x="15.75" y="0.02949" z="0" /> <rotate angle="16.85" x="0.9438" y="1" z="-0.5961" /> <scale x="0.1197" y="0.05778" z="0.101" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="249.8" x="0" y="1" z="0" /> <translate x="16.17" y="0.107" z="0" /> <rotate angle="254.7" x="0.9423" y="1" z="0.08368" /> <scale x="0.06303" y="0.05922" z="0.05762" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="143.8" x="0" y="1" z="0" /> <translate x="15.93" y="0.3746" z="0" /> <rotate angle="136" x="-0.7546" y="1" z="0.4019" /> <scale x="0.06057" y="0.04643" z="0.04038" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="5.353" x="0" y="1" z="0" /> <translate x="16.64" y="0.6106" z="0" /> <rotate angle="315" x="-0.6954" y="1" z="0.4313" /> <scale x="0.05827" y="0.05067" z="0.07236" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="154.8" x="0" y="1" z="0" /> <translate x="15.23" y="0.2633" z="0" /> <rotate angle="195.3" x="0.7647" y="1" z="-0.0495" /> <scale x="0.103" y="0.04958" z="0.09132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="89.68" x="0" y="1" z="0" /> <translate x="16.6" y="0.4156" z="0" /> <rotate angle="56.54" x="0.8369" y="1" z="-0.7052" /> <scale x="0.04864" y="0.04432" z="0.08039" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="334.1" x="0" y="1" z="0" /> <translate x="15" y="0.3365" z="0" /> <rotate angle="81.65" x="0.9868" y="1" z="0.1395" /> <scale x="0.1014" y="0.08331" z="0.1247" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="291.2" x="0" y="1" z="0" /> <translate x="15.4" y="0.5588" z="0" /> <rotate angle="356.2" x="0.7678" y="1" z="0.4975" /> <scale x="0.06844" y="0.07841" z="0.08539" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="259.9" x="0" y="1" z="0" /> <translate x="15.24" y="-0.009741" z="0" /> <rotate angle="36.54" x="-0.5622" y="1" z="0.5285" /> <scale x="0.1295" y="0.0733" z="0.08506" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="276.3" x="0" y="1" z="0" /> <translate x="16.29" y="-0.5601" z="0" /> <rotate angle="265" x="0.6692" y="1" z="0.4871" /> <scale x="0.04487" y="0.04165" z="0.04594" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.4" x="0" y="1" z="0" /> <translate x="16.06" y="0.6065" z="0" /> <rotate angle="304.2" x="0.625" y="1" z="0.5553" /> <scale x="0.07036" y="0.05553" z="0.05411" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="32.96" x="0" y="1" z="0" /> <translate x="15.37" y="-0.002722" z="0" /> <rotate angle="170.7" x="-0.397" y="1" z="-0.2383" /> <scale x="0.1204" y="0.07364" z="0.07991" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="281.6" x="0" y="1" z="0" /> <translate x="15.55" y="-0.6354" z="0" /> <rotate angle="312.1" x="0.2952" y="1" z="0.7025" /> <scale x="0.11" y="0.06339" z="0.1048" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.1" x="0" y="1" z="0" /> <translate x="16.89" y="0.3575" z="0" /> <rotate angle="236" x="-0.9657" y="1" z="0.2286" /> <scale x="0.06668" y="0.04147" z="0.0635" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.5" x="0" y="1" z="0" /> <translate x="15.41" y="0.08885" z="0" /> <rotate angle="27.03" x="-0.8897" y="1" z="0.7751" /> <scale x="0.1059" y="0.06725" z="0.1105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="334.2" x="0" y="1" z="0" /> <translate x="16.79" y="0.5749" z="0" /> <rotate angle="348" x="-0.1282" y="1" z="-0.5967" /> <scale x="0.09281" y="0.07424" z="0.1155" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="193.6" x="0" y="1" z="0" /> <translate x="15.75" y="-0.01893" z="0" /> <rotate angle="192.4" x="-0.7427" y="1" z="0.07358" /> <scale x="0.1414" y="0.09566" z="0.08452" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="294.7" x="0" y="1" z="0" /> <translate x="16.25" y="-0.201" z="0" /> <rotate angle="243.6" x="-0.198" y="1" z="-0.2053" /> <scale x="0.1514" y="0.09847" z="0.09055" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="136.2" x="0" y="1" z="0" /> <translate x="15.45" y="0.04139" z="0" /> <rotate angle="270.2" x="0.005385" y="1" z="-0.6763" /> <scale x="0.05739" y="0.0425" z="0.05046" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="96.46" x="0" y="1" z="0" /> <translate x="16.02" y="-0.2489" z="0" /> <rotate angle="91.57" x="-0.7493" y="1" z="0.2518" /> <scale x="0.09798" y="0.09714" z="0.1125" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="305" x="0" y="1" z="0" /> <translate x="16.8" y="-0.429" z="0" /> <rotate angle="106.7" x="0.7232" y="1" z="-0.4536" /> <scale x="0.1355" y="0.09488" z="0.09616" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.3" x="0" y="1" z="0" /> <translate x="16" y="0.169" z="0" /> <rotate angle="58.44" x="0.9732" y="1" z="-0.6684" /> <scale x="0.0683" y="0.05302" z="0.04364" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288" x="0" y="1" z="0" /> <translate x="16.07" y="0.019" z="0" /> <rotate angle="257.5" x="-0.9165" y="1" z="0.8844" /> <scale x="0.1353" y="0.0757" z="0.1376" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="105.2" x="0" y="1" z="0" /> <translate x="15.83" y="-0.4402" z="0" /> <rotate angle="35.45" x="0.005214" y="1" z="-0.6214" /> <scale x="0.06751" y="0.08596" z="0.09258" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="155.4" x="0" y="1" z="0" /> <translate x="16.34" y="-0.06881" z="0" /> <rotate angle="226.2" x="-0.6287" y="1" z="0.2194" /> <scale x="0.08594" y="0.07711" z="0.1381" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="89.29" x="0" y="1" z="0" /> <translate x="15.05" y="-0.09303" z="0" /> <rotate angle="269.7" x="-0.7145" y="1" z="-0.8828" /> <scale x="0.05826" y="0.05193" z="0.03901" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="5.999" x="0" y="1" z="0" /> <translate x="14.94" y="-0.1431" z="0" /> <rotate angle="17.01" x="-0.1858" y="1" z="-0.3558" /> <scale x="0.1316" y="0.06401" z="0.08358" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="69.14" x="0" y="1" z="0" /> <translate x="16.53" y="0.3921" z="0" /> <rotate angle="356" x="-0.467" y="1" z="-0.09792" /> <scale x="0.05781" y="0.03449" z="0.0433" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="237.9" x="0" y="1" z="0" /> <translate x="16.9" y="0.3023" z="0" /> <rotate angle="210.3" x="-0.2301" y="1" z="0.64" /> <scale x="0.06884" y="0.07757" z="0.09927" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.76" x="0" y="1" z="0" /> <translate x="15.99" y="-0.7532" z="0" /> <rotate angle="136.8" x="-0.8745" y="1" z="0.9854" /> <scale x="0.09292" y="0.08296" z="0.1165" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="163.6" x="0" y="1" z="0" /> <translate x="15.18" y="-0.213" z="0" /> <rotate angle="202.9" x="0.8897" y="1" z="0.536" /> <scale x="0.03811" y="0.05183" z="0.04213" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="212.9" x="0" y="1" z="0" /> <translate x="15.47" y="-0.2924" z="0" /> <rotate angle="320.3" x="0.1822" y="1" z="-0.466" /> <scale x="0.04907" y="0.04482" z="0.06208" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="261.1" x="0" y="1" z="0" /> <translate x="15.2" y="-0.5633" z="0" /> <rotate angle="167.3" x="0.1075" y="1" z="-0.6242" /> <scale x="0.03504" y="0.04124" z="0.05199" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="75.73" x="0" y="1" z="0" /> <translate x="16.07" y="-0.3383" z="0" /> <rotate angle="176.6" x="-0.8923" y="1" z="-0.6031" /> <scale x="0.1199" y="0.1098" z="0.09007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="67.88" x="0" y="1" z="0" /> <translate x="15.67" y="0.2345" z="0" /> <rotate angle="25.59" x="-0.2618" y="1" z="0.5683" /> <scale x="0.06846" y="0.03912" z="0.04793" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="196.6" x="0" y="1" z="0" /> <translate x="16.69" y="-0.3726" z="0" /> <rotate angle="80.75" x="0.5945" y="1" z="-0.8843" /> <scale x="0.09421" y="0.06117" z="0.06146" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="64.95" x="0" y="1" z="0" /> <translate x="16.15" y="-0.3379" z="0" /> <rotate angle="212.3" x="-0.9225" y="1" z="-0.1758" /> <scale x="0.09933" y="0.08731" z="0.09654" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="350.6" x="0" y="1" z="0" /> <translate x="16.05" y="-0.2642" z="0" /> <rotate angle="306.3" x="-0.5477" y="1" z="0.3368" /> <scale x="0.1252" y="0.098" z="0.1525" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.6" x="0" y="1" z="0" /> <translate x="15.61" y="0.4116" z="0" /> <rotate angle="312.2" x="-0.7419" y="1" z="-0.1912" /> <scale x="0.103" y="0.1084" z="0.1113" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.17" x="0" y="1" z="0" /> <translate x="16.62" y="0.3105" z="0" /> <rotate angle="49.49" x="0.8379" y="1" z="0.6047" /> <scale x="0.1049" y="0.06175" z="0.07231" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="189.7" x="0" y="1" z="0" /> <translate x="16.36" y="-0.2581" z="0" /> <rotate angle="313.8" x="-0.04913" y="1" z="-0.1457" /> <scale x="0.1269" y="0.07413" z="0.1255" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="232" x="0" y="1" z="0" /> <translate x="15.28" y="0.08193" z="0" /> <rotate angle="13.54" x="-0.6773" y="1" z="-0.3898" /> <scale x="0.09941" y="0.1121" z="0.1297" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="249.2" x="0" y="1" z="0" /> <translate x="15.16" y="0.5221" z="0" /> <rotate angle="301.6" x="-0.6175" y="1" z="0.1184" /> <scale x="0.07893" y="0.06639" z="0.0955" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="218.2" x="0" y="1" z="0" /> <translate x="16" y="-0.2817" z="0" /> <rotate angle="236.9" x="0.9156" y="1" z="-0.4926" /> <scale x="0.06758" y="0.05831" z="0.06814" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="207" x="0" y="1" z="0" /> <translate x="16.55" y="-0.1973" z="0" /> <rotate angle="72.9" x="-0.2124" y="1" z="0.965" /> <scale x="0.06919" y="0.07942" z="0.1175" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="163.5" x="0" y="1" z="0" /> <translate x="15.99" y="-0.5578" z="0" /> <rotate angle="221.4" x="-0.3992" y="1" z="-0.8964" /> <scale x="0.1004" y="0.07145" z="0.07621" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.7" x="0" y="1" z="0" /> <translate x="14.99" y="-0.3917" z="0" /> <rotate angle="59.73" x="-0.2935" y="1" z="-0.09896" /> <scale x="0.08069" y="0.06612" z="0.05478" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.03" x="0" y="1" z="0" /> <translate x="16.51" y="0.2398" z="0" /> <rotate angle="305.2" x="-0.9664" y="1" z="-0.6134" /> <scale x="0.07016" y="0.04169" z="0.06426" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="26" x="0" y="1" z="0" /> <translate x="16.57" y="0.3639" z="0" /> <rotate angle="175.9" x="0.4599" y="1" z="0.2021" /> <scale x="0.08484" y="0.09635" z="0.08067" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="23.69" x="0" y="1" z="0" /> <translate x="14.99" y="0.3396" z="0" /> <rotate angle="71.38" x="0.784" y="1" z="0.8373" /> <scale x="0.1064" y="0.07486" z="0.1307" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="281.5" x="0" y="1" z="0" /> <translate x="16.45" y="0.7735" z="0" /> <rotate angle="4.582" x="0.3891" y="1" z="-0.1103" /> <scale x="0.132" y="0.08276" z="0.1247" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="354.3" x="0" y="1" z="0" /> <translate x="16.47" y="-0.5245" z="0" /> <rotate angle="92.7" x="0.4067" y="1" z="0.8324" /> <scale x="0.09918" y="0.05591" z="0.07738" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="226.2" x="0" y="1" z="0" /> <translate x="16.42" y="0.1601" z="0" /> <rotate angle="271.4" x="-0.1615" y="1" z="0.3898" /> <scale x="0.07659" y="0.06828" z="0.102" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="120.3" x="0" y="1" z="0" /> <translate x="15.53" y="0.1765" z="0" /> <rotate angle="263.3" x="-0.3064" y="1" z="0.8757" /> <scale x="0.0706" y="0.0896" z="0.06499" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="103.2" x="0" y="1" z="0" /> <translate x="14.95" y="0.3158" z="0" /> <rotate angle="158.8" x="0.3216" y="1" z="0.3625" /> <scale x="0.09469" y="0.09472" z="0.1124" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.3" x="0" y="1" z="0" /> <translate x="15.29" y="-0.2588" z="0" /> <rotate angle="188.8" x="-0.2094" y="1" z="-0.4089" /> <scale x="0.0353" y="0.0342" z="0.03339" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="270.2" x="0" y="1" z="0" /> <translate x="16.38" y="-0.3732" z="0" /> <rotate angle="354.6" x="-0.5349" y="1" z="-0.5581" /> <scale x="0.04871" y="0.0459" z="0.04897" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="117.8" x="0" y="1" z="0" /> <translate x="15.37" y="0.1443" z="0" /> <rotate angle="276" x="0.2762" y="1" z="-0.4679" /> <scale x="0.101" y="0.07735" z="0.06159" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="2.472" x="0" y="1" z="0" /> <translate x="16.62" y="0.2263" z="0" /> <rotate angle="340.3" x="0.8312" y="1" z="0.6989" /> <scale x="0.04442" y="0.03761" z="0.06139" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="304.3" x="0" y="1" z="0" /> <translate x="15.84" y="0.2404" z="0" /> <rotate angle="18.1" x="-0.4095" y="1" z="0.711" /> <scale x="0.04052" y="0.03443" z="0.04693" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.03" x="0" y="1" z="0" /> <translate x="15.92" y="0.0884" z="0" /> <rotate angle="10.88" x="0.7813" y="1" z="0.5907" /> <scale x="0.0827" y="0.1039" z="0.1196" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36.51" x="0" y="1" z="0" /> <translate x="16.82" y="-0.4398" z="0" /> <rotate angle="65.27" x="-0.9319" y="1" z="0.1491" /> <scale x="0.04247" y="0.05214" z="0.06668" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="110.9" x="0" y="1" z="0" /> <translate x="15.59" y="-0.2314" z="0" /> <rotate angle="259.4" x="0.1359" y="1" z="0.9071" /> <scale x="0.1228" y="0.07645" z="0.1322" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="171.3" x="0" y="1" z="0" /> <translate x="16.2" y="0.2782" z="0" /> <rotate angle="248.8" x="-0.891" y="1" z="-0.4955" /> <scale x="0.06418" y="0.0539" z="0.05151" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="210.7" x="0" y="1" z="0" /> <translate x="14.95" y="0.1018" z="0" /> <rotate angle="60.12" x="0.5004" y="1" z="0.7384" /> <scale x="0.08251" y="0.06212" z="0.0644" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="29.27" x="0" y="1" z="0" /> <translate x="15.74" y="-0.5141" z="0" /> <rotate angle="341.3" x="0.3669" y="1" z="0.341" /> <scale x="0.06951" y="0.04914" z="0.06869" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.1" x="0" y="1" z="0" /> <translate x="15.45" y="-0.1587" z="0" /> <rotate angle="324.9" x="0.03366" y="1" z="0.9577" /> <scale x="0.08735" y="0.06173" z="0.06384" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="235.1" x="0" y="1" z="0" /> <translate x="16.37" y="-0.6077" z="0" /> <rotate angle="63.57" x="-0.2633" y="1" z="-0.1733" /> <scale x="0.09183" y="0.06332" z="0.08431" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="267.4" x="0" y="1" z="0" /> <translate x="15.22" y="0.8967" z="0" /> <rotate angle="7.019" x="-0.1149" y="1" z="0.6628" /> <scale x="0.06278" y="0.04563" z="0.07105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271.8" x="0" y="1" z="0" /> <translate x="15.61" y="-0.3502" z="0" /> <rotate angle="69.11" x="-0.4291" y="1" z="0.1158" /> <scale x="0.03029" y="0.02796" z="0.04948" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="251" x="0" y="1" z="0" /> <translate x="16.2" y="-0.03577" z="0" /> <rotate angle="135.8" x="-0.4166" y="1" z="-0.5856" /> <scale x="0.06137" y="0.04105" z="0.07981" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177.7" x="0" y="1" z="0" /> <translate x="15.2" y="-0.07559" z="0" /> <rotate angle="313.8" x="-0.881" y="1" z="-0.1743" /> <scale x="0.05808" y="0.04178" z="0.04367" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="105.5" x="0" y="1" z="0" /> <translate x="15.02" y="0.1467" z="0" /> <rotate angle="136.6" x="0.801" y="1" z="0.2695" /> <scale x="0.06427" y="0.05834" z="0.057" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="160.4" x="0" y="1" z="0" /> <translate x="15.32" y="0.1796" z="0" /> <rotate angle="9.25" x="-0.5146" y="1" z="-0.5187" /> <scale x="0.07454" y="0.04616" z="0.0608" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.98" x="0" y="1" z="0" /> <translate x="16.55" y="-0.7882" z="0" /> <rotate angle="209.2" x="-0.611" y="1" z="0.8184" /> <scale x="0.1119" y="0.1156" z="0.1106" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="185.5" x="0" y="1" z="0" /> <translate x="16.08" y="0.1168" z="0" /> <rotate angle="107.6" x="-0.6949" y="1" z="-0.5534" /> <scale x="0.09477" y="0.06641" z="0.08795" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349.6" x="0" y="1" z="0" /> <translate x="16.08" y="-0.41" z="0" /> <rotate angle="356.1" x="0.8066" y="1" z="-0.8575" /> <scale x="0.03384" y="0.0347" z="0.04193" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.2" x="0" y="1" z="0" /> <translate x="16.87" y="-0.02183" z="0" /> <rotate angle="257.9" x="0.6407" y="1" z="-0.3253" /> <scale x="0.08004" y="0.06492" z="0.0875" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="286.3" x="0" y="1" z="0" /> <translate x="16.09" y="-0.866" z="0" /> <rotate angle="273.6" x="0.3947" y="1" z="-0.7084" /> <scale x="0.1131" y="0.1073" z="0.1539" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="55.98" x="0" y="1" z="0" /> <translate x="15.54" y="-0.05214" z="0" /> <rotate angle="197.5" x="0.4362" y="1" z="0.8935" /> <scale x="0.07671" y="0.06731" z="0.0861" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.27" x="0" y="1" z="0" /> <translate x="15.07" y="-0.07364" z="0" /> <rotate angle="46.84" x="-0.2758" y="1" z="-0.5615" /> <scale x="0.1235" y="0.1134" z="0.1323" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162" x="0" y="1" z="0" /> <translate x="15.47" y="0.4799" z="0" /> <rotate angle="314.7" x="0.8919" y="1" z="0.4691" /> <scale x="0.07413" y="0.05617" z="0.05311" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="130.7" x="0" y="1" z="0" /> <translate x="16.16" y="-0.5691" z="0" /> <rotate angle="56.24" x="0.5911" y="1" z="-0.3827" /> <scale x="0.09852" y="0.08613" z="0.08213" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="252.9" x="0" y="1" z="0" /> <translate x="15.76" y="-0.06974" z="0" /> <rotate angle="166.8" x="-0.007724" y="1" z="0.7811" /> <scale x="0.05262" y="0.0336" z="0.03934" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="250.9" x="0" y="1" z="0" /> <translate x="15.77" y="-0.2784" z="0" /> <rotate angle="217.4" x="0.879" y="1" z="0.202" /> <scale x="0.08445" y="0.05194" z="0.07003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="75.53" x="0" y="1" z="0" /> <translate x="16.83" y="0.07101" z="0" /> <rotate angle="297.5" x="0.4355" y="1" z="0.5526" /> <scale x="0.05267" y="0.06618" z="0.06077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="203.2" x="0" y="1" z="0" /> <translate x="15.38" y="-0.2381" z="0" /> <rotate angle="278.6" x="-0.7193" y="1" z="-0.1262" /> <scale x="0.04569" y="0.02617" z="0.04374" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.8" x="0" y="1" z="0" /> <translate x="15.2" y="0.1439" z="0" /> <rotate angle="323.1" x="-0.7773" y="1" z="0.1461" /> <scale x="0.04401" y="0.03828" z="0.0702" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="148" x="0" y="1" z="0" /> <translate x="14.96" y="0.4586" z="0" /> <rotate angle="102.8" x="-0.3044" y="1" z="0.8982" /> <scale x="0.06827" y="0.03806" z="0.07984" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="50.2" x="0" y="1" z="0" /> <translate x="15.16" y="-0.2989" z="0" /> <rotate angle="15.8" x="-0.254" y="1" z="0.7054" /> <scale x="0.07211" y="0.06733" z="0.0652" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="155.7" x="0" y="1" z="0" /> <translate x="15.02" y="0.05237" z="0" /> <rotate angle="241.5" x="0.4383" y="1" z="-0.9106" /> <scale x="0.05223" y="0.04624" z="0.05566" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="52.41" x="0" y="1" z="0" /> <translate x="16.54" y="0.4378" z="0" /> <rotate angle="79.7" x="0.6796" y="1" z="0.6866" /> <scale x="0.06243" y="0.03526" z="0.06184" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="168.2" x="0" y="1" z="0" /> <translate x="16.35" y="-0.4346" z="0" /> <rotate angle="128.5" x="0.3669" y="1" z="-0.7185" /> <scale x="0.1545" y="0.1074" z="0.1337" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="164.9" x="0" y="1" z="0" /> <translate x="15.07" y="0.4351" z="0" /> <rotate angle="194.2" x="-0.01947" y="1" z="-0.6309" /> <scale x="0.06461" y="0.07676" z="0.06851" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="357.7" x="0" y="1" z="0" /> <translate x="16.42" y="0.2839" z="0" /> <rotate angle="339" x="-0.6442" y="1" z="-0.6885" /> <scale x="0.1058" y="0.116" z="0.1499" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="30" x="0" y="1" z="0" /> <translate x="15.08" y="-0.03391" z="0" /> <rotate angle="259.4" x="0.9162" y="1" z="-0.4065" /> <scale x="0.07471" y="0.07293" z="0.05956" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="145.3" x="0" y="1" z="0" /> <translate x="16.38" y="-0.1077" z="0" /> <rotate angle="169.3" x="-0.7077" y="1" z="0.1153" /> <scale x="0.08151" y="0.06739" z="0.05625" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="141.6" x="0" y="1" z="0" /> <translate x="16.84" y="-0.1569" z="0" /> <rotate angle="40.72" x="-0.3039" y="1" z="0.8425" /> <scale x="0.1349" y="0.08503" z="0.1241" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="352.8" x="0" y="1" z="0" /> <translate x="15.25" y="-1.079" z="0" /> <rotate angle="93.94" x="0.7598" y="1" z="-0.09996" /> <scale x="0.0797" y="0.07168" z="0.08928" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.2" x="0" y="1" z="0" /> <translate x="16.34" y="0.4178" z="0" /> <rotate angle="292.7" x="0.3883" y="1" z="0.4995" /> <scale x="0.1082" y="0.06434" z="0.06761" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.1" x="0" y="1" z="0" /> <translate x="15.3" y="-0.05222" z="0" /> <rotate angle="311.6" x="-0.8862" y="1" z="-0.669" /> <scale x="0.129" y="0.1164" z="0.123" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.1" x="0" y="1" z="0" /> <translate x="16.23" y="-0.102" z="0" /> <rotate angle="254.2" x="0.1861" y="1" z="-0.5274" /> <scale x="0.08896" y="0.1144" z="0.1006" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.2" x="0" y="1" z="0" /> <translate x="15.38" y="0.0889" z="0" /> <rotate angle="43.34" x="0.3935" y="1" z="-0.4767" /> <scale x="0.07625" y="0.07192" z="0.07646" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="341.5" x="0" y="1" z="0" /> <translate x="15.71" y="-0.04277" z="0" /> <rotate angle="357.9" x="-0.3996" y="1" z="-0.9267" /> <scale x="0.1117" y="0.1082" z="0.1089" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="1.394" x="0" y="1" z="0" /> <translate x="15.98" y="0.5554" z="0" /> <rotate angle="130.8" x="-0.6212" y="1" z="0.08909" /> <scale x="0.08388" y="0.07366" z="0.09094" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="239.9" x="0" y="1" z="0" /> <translate x="14.95" y="0.1991" z="0" /> <rotate angle="209.3" x="-0.1842" y="1" z="0.01627" /> <scale x="0.06875" y="0.07195" z="0.0781" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="31.15" x="0" y="1" z="0" /> <translate x="16.86" y="-0.1843" z="0" /> <rotate angle="284.8" x="-0.1517" y="1" z="-0.7668" /> <scale x="0.07037" y="0.07351" z="0.06865" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206.7" x="0" y="1" z="0" /> <translate x="15.46" y="0.3189" z="0" /> <rotate angle="109" x="-0.7411" y="1" z="0.1625" /> <scale x="0.1222" y="0.1148" z="0.137" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="68.69" x="0" y="1" z="0" /> <translate x="16.41" y="1.011" z="0" /> <rotate angle="172.8" x="0.9399" y="1" z="-0.1005" /> <scale x="0.07783" y="0.08519" z="0.1198" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="6.296" x="0" y="1" z="0" /> <translate x="15.82" y="-0.4694" z="0" /> <rotate angle="5.138" x="-0.8972" y="1" z="0.4222" /> <scale x="0.1111" y="0.05787" z="0.08092" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.86" x="0" y="1" z="0" /> <translate x="15.34" y="0.6253" z="0" /> <rotate angle="252.5" x="0.3929" y="1" z="-0.7227" /> <scale x="0.09906" y="0.05492" z="0.05557" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="334.1" x="0" y="1" z="0" /> <translate x="16.63" y="0.6005" z="0" /> <rotate angle="127.6" x="-0.3285" y="1" z="-0.3739" /> <scale x="0.09997" y="0.05794" z="0.0969" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="29.18" x="0" y="1" z="0" /> <translate x="16.52" y="-0.2542" z="0" /> <rotate angle="196.2" x="-0.6659" y="1" z="0.9217" /> <scale x="0.07676" y="0.0876" z="0.07765" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="114.8" x="0" y="1" z="0" /> <translate x="15.95" y="-0.05814" z="0" /> <rotate angle="133.8" x="0.7234" y="1" z="-0.3447" /> <scale x="0.03593" y="0.02813" z="0.04677" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.32" x="0" y="1" z="0" /> <translate x="15.81" y="0.7555" z="0" /> <rotate angle="76.91" x="-0.6406" y="1" z="0.04298" /> <scale x="0.0378" y="0.03864" z="0.04989" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="160.3" x="0" y="1" z="0" /> <translate x="15.86" y="-0.09206" z="0" /> <rotate angle="55.22" x="-0.3391" y="1" z="-0.3842" /> <scale x="0.03034" y="0.03769" z="0.04605" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.3" x="0" y="1" z="0" /> <translate x="15.72" y="-0.1695" z="0" /> <rotate angle="231" x="-0.1063" y="1" z="0.7443" /> <scale x="0.07837" y="0.0643" z="0.08708" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="296.1" x="0" y="1" z="0" /> <translate x="16.23" y="0.8885" z="0" /> <rotate angle="220.3" x="0.01022" y="1" z="-0.8154" /> <scale x="0.09003" y="0.09078" z="0.09405" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="28.6" x="0" y="1" z="0" /> <translate x="15.83" y="-0.01584" z="0" /> <rotate angle="251.3" x="0.4157" y="1" z="-0.1699" /> <scale x="0.09081" y="0.0759" z="0.104" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="61.86" x="0" y="1" z="0" /> <translate x="16.64" y="0.2298" z="0" /> <rotate angle="185.2" x="0.1496" y="1" z="0.3733" /> <scale x="0.06038" y="0.0485" z="0.04343" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="26.61" x="0" y="1" z="0" /> <translate x="16.35" y="0.06006" z="0" /> <rotate angle="222.5" x="0.6251" y="1" z="0.02958" /> <scale x="0.05987" y="0.04179" z="0.07752" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="39.72" x="0" y="1" z="0" /> <translate x="15.7" y="0.1405" z="0" /> <rotate angle="275.2" x="0.9814" y="1" z="-0.9345" /> <scale x="0.0788" y="0.08506" z="0.08162" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="130.9" x="0" y="1" z="0" /> <translate x="16.85" y="0.07567" z="0" /> <rotate angle="139.1" x="0.3409" y="1" z="0.5882" /> <scale x="0.05545" y="0.06226" z="0.0784" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="127.6" x="0" y="1" z="0" /> <translate x="14.9" y="-0.3776" z="0" /> <rotate angle="218.6" x="-0.9555" y="1" z="0.8257" /> <scale x="0.1224" y="0.09692" z="0.1177" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="343.5" x="0" y="1" z="0" /> <translate x="14.96" y="0.3826" z="0" /> <rotate angle="313.2" x="0.09181" y="1" z="0.8879" /> <scale x="0.03602" y="0.0267" z="0.04711" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.11" x="0" y="1" z="0" /> <translate x="15.29" y="-0.2855" z="0" /> <rotate angle="81.52" x="-0.433" y="1" z="-0.2093" /> <scale x="0.07243" y="0.05206" z="0.05048" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="235.6" x="0" y="1" z="0" /> <translate x="16.45" y="0.256" z="0" /> <rotate angle="342.7" x="-0.08547" y="1" z="0.4381" /> <scale x="0.09395" y="0.08511" z="0.1164" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="298.5" x="0" y="1" z="0" /> <translate x="15.82" y="-0.4337" z="0" /> <rotate angle="175.1" x="0.7376" y="1" z="0.2825" /> <scale x="0.1265" y="0.06914" z="0.1242" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.9" x="0" y="1" z="0" /> <translate x="16.61" y="0.4225" z="0" /> <rotate angle="66.99" x="0.5596" y="1" z="-0.8236" /> <scale x="0.04103" y="0.03757" z="0.05631" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126" x="0" y="1" z="0" /> <translate x="15.83" y="-0.09275" z="0" /> <rotate angle="140.1" x="0.7451" y="1" z="-0.3924" /> <scale x="0.1299" y="0.08775" z="0.1179" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="65.04" x="0" y="1" z="0" /> <translate x="15.39" y="-0.4155" z="0" /> <rotate angle="151.2" x="0.7894" y="1" z="0.9218" /> <scale x="0.07416" y="0.0547" z="0.05298" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="80.17" x="0" y="1" z="0" /> <translate x="16.79" y="1.188" z="0" /> <rotate angle="332.8" x="0.6402" y="1" z="0.1443" /> <scale x="0.08764" y="0.04218" z="0.07665" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="56.05" x="0" y="1" z="0" /> <translate x="15.37" y="0.4561" z="0" /> <rotate angle="220.7" x="-0.3935" y="1" z="-0.5734" /> <scale x="0.1523" y="0.08597" z="0.1132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="312.8" x="0" y="1" z="0" /> <translate x="15.12" y="-0.2397" z="0" /> <rotate angle="5.931" x="0.6204" y="1" z="0.5853" /> <scale x="0.1007" y="0.07395" z="0.09588" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.2307" x="0" y="1" z="0" /> <translate x="15.35" y="-0.2646" z="0" /> <rotate angle="31.58" x="-0.4803" y="1" z="0.6405" /> <scale x="0.1292" y="0.08626" z="0.1304" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="285.7" x="0" y="1" z="0" /> <translate x="15.35" y="-0.3409" z="0" /> <rotate angle="250.5" x="-0.2765" y="1" z="0.4285" /> <scale x="0.09998" y="0.07747" z="0.1232" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="94.43" x="0" y="1" z="0" /> <translate x="15.9" y="-0.1584" z="0" /> <rotate angle="112.2" x="-0.2967" y="1" z="-0.346" /> <scale x="0.05156" y="0.04366" z="0.04284" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="182.4" x="0" y="1" z="0" /> <translate x="16.7" y="0.1716" z="0" /> <rotate angle="265.9" x="0.8158" y="1" z="-0.1976" /> <scale x="0.03923" y="0.04973" z="0.06024" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="61.65" x="0" y="1" z="0" /> <translate x="15.08" y="-0.2376" z="0" /> <rotate angle="29.28" x="-0.5715" y="1" z="0.107" /> <scale x="0.08817" y="0.04816" z="0.07311" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="234" x="0" y="1" z="0" /> <translate x="16.78" y="-0.1089" z="0" /> <rotate angle="41.49" x="0.07322" y="1" z="-0.08661" /> <scale x="0.03701" y="0.02796" z="0.03192" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="326.4" x="0" y="1" z="0" /> <translate x="15.87" y="0.23" z="0" /> <rotate angle="269.8" x="-0.5308" y="1" z="-0.3091" /> <scale x="0.03766" y="0.04209" z="0.0616" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="157.5" x="0" y="1" z="0" /> <translate x="15.77" y="-0.04117" z="0" /> <rotate angle="136.8" x="0.3747" y="1" z="-0.5865" /> <scale x="0.05204" y="0.04195" z="0.05453" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="40.52" x="0" y="1" z="0" /> <translate x="14.9" y="0.1986" z="0" /> <rotate angle="173.3" x="0.08144" y="1" z="-0.6093" /> <scale x="0.08248" y="0.05676" z="0.0588" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="161.2" x="0" y="1" z="0" /> <translate x="16.76" y="-1.008" z="0" /> <rotate angle="159.5" x="-0.6224" y="1" z="0.3169" /> <scale x="0.08166" y="0.1017" z="0.1172" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="68.51" x="0" y="1" z="0" /> <translate x="15.82" y="0.3436" z="0" /> <rotate angle="184.6" x="0.2368" y="1" z="0.3093" /> <scale x="0.05083" y="0.05291" z="0.05676" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="216.9" x="0" y="1" z="0" /> <translate x="15.47" y="0.1115" z="0" /> <rotate angle="211.5" x="-0.9066" y="1" z="-0.006496" /> <scale x="0.1512" y="0.09833" z="0.1084" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="282" x="0" y="1" z="0" /> <translate x="16.83" y="0.4647" z="0" /> <rotate angle="347" x="-0.7853" y="1" z="-0.7425" /> <scale x="0.03953" y="0.03816" z="0.05134" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.5" x="0" y="1" z="0" /> <translate x="16.49" y="0.3369" z="0" /> <rotate angle="273.9" x="0.02041" y="1" z="0.07634" /> <scale x="0.09902" y="0.06984" z="0.07723" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246" x="0" y="1" z="0" /> <translate x="16.42" y="0.06149" z="0" /> <rotate angle="279.6" x="-0.07811" y="1" z="0.06566" /> <scale x="0.07001" y="0.0737" z="0.05678" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="90.24" x="0" y="1" z="0" /> <translate x="16.79" y="-0.1023" z="0" /> <rotate angle="53.29" x="-0.4234" y="1" z="-0.9428" /> <scale x="0.05601" y="0.04227" z="0.03312" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.1" x="0" y="1" z="0" /> <translate x="16.6" y="0.2902" z="0" /> <rotate angle="114.4" x="-0.4683" y="1" z="0.2055" /> <scale x="0.105" y="0.1039" z="0.0925" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="167.9" x="0" y="1" z="0" /> <translate x="15.15" y="-0.9107" z="0" /> <rotate angle="178.8" x="0.3921" y="1" z="-0.5964" /> <scale x="0.1278" y="0.1124" z="0.118" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="213.6" x="0" y="1" z="0" /> <translate x="15.9" y="0.04406" z="0" /> <rotate angle="41.23" x="-0.1065" y="1" z="-0.8887" /> <scale x="0.06671" y="0.04484" z="0.07253" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.4" x="0" y="1" z="0" /> <translate x="15.09" y="0.02996" z="0" /> <rotate angle="52.04" x="0.339" y="1" z="-0.513" /> <scale x="0.09902" y="0.1106" z="0.101" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="292.7" x="0" y="1" z="0" /> <translate x="15.85" y="-0.05978" z="0" /> <rotate angle="29.54" x="-0.5246" y="1" z="-0.5625" /> <scale x="0.06757" y="0.04416" z="0.05503" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="57.26" x="0" y="1" z="0" /> <translate x="15.73" y="-0.4466" z="0" /> <rotate angle="307.6" x="-0.7171" y="1" z="-0.4503" /> <scale x="0.09941" y="0.07576" z="0.08803" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.356" x="0" y="1" z="0" /> <translate x="16.72" y="0.1473" z="0" /> <rotate angle="335.1" x="0.8027" y="1" z="-0.3373" /> <scale x="0.1126" y="0.1117" z="0.1236" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="100.4" x="0" y="1" z="0" /> <translate x="15.73" y="0.3784" z="0" /> <rotate angle="150.9" x="0.5898" y="1" z="0.7937" /> <scale x="0.05184" y="0.05471" z="0.09109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="337.4" x="0" y="1" z="0" /> <translate x="16.37" y="-0.1072" z="0" /> <rotate angle="267.6" x="-0.8882" y="1" z="0.2967" /> <scale x="0.07454" y="0.08269" z="0.1002" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.4" x="0" y="1" z="0" /> <translate x="15.17" y="-0.1783" z="0" /> <rotate angle="4.778" x="0.5864" y="1" z="-0.1659" /> <scale x="0.04801" y="0.04151" z="0.06121" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="100.3" x="0" y="1" z="0" /> <translate x="15.4" y="0.3417" z="0" /> <rotate angle="257.4" x="0.1456" y="1" z="0.6226" /> <scale x="0.07252" y="0.06066" z="0.06559" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="262.4" x="0" y="1" z="0" /> <translate x="16.43" y="0.3218" z="0" /> <rotate angle="123.4" x="-0.6953" y="1" z="0.3948" /> <scale x="0.06039" y="0.03355" z="0.06322" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="66.7" x="0" y="1" z="0" /> <translate x="15.63" y="0.04946" z="0" /> <rotate angle="285.3" x="0.9346" y="1" z="0.2417" /> <scale x="0.08587" y="0.06416" z="0.08731" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="153.5" x="0" y="1" z="0" /> <translate x="15.89" y="-0.3813" z="0" /> <rotate angle="319.2" x="-0.09226" y="1" z="0.3937" /> <scale x="0.0997" y="0.08273" z="0.09968" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="318.6" x="0" y="1" z="0" /> <translate x="15.87" y="0.5426" z="0" /> <rotate angle="198.6" x="0.9239" y="1" z="0.197" /> <scale x="0.09879" y="0.07558" z="0.138" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="92.85" x="0" y="1" z="0" /> <translate x="15.14" y="0.2146" z="0" /> <rotate angle="17.17" x="0.5631" y="1" z="0.3504" /> <scale x="0.0558" y="0.04868" z="0.05731" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="117" x="0" y="1" z="0" /> <translate x="16.74" y="-0.1592" z="0" /> <rotate angle="272.2" x="0.3681" y="1" z="0.4033" /> <scale x="0.0981" y="0.05379" z="0.07475" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="249.5" x="0" y="1" z="0" /> <translate x="14.95" y="0.06286" z="0" /> <rotate angle="154.2" x="-0.7202" y="1" z="-0.3293" /> <scale x="0.05449" y="0.04944" z="0.04682" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="124" x="0" y="1" z="0" /> <translate x="15.13" y="-0.08043" z="0" /> <rotate angle="145.9" x="0.8914" y="1" z="-0.3851" /> <scale x="0.08065" y="0.07639" z="0.1387" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="186.8" x="0" y="1" z="0" /> <translate x="15.95" y="-0.8737" z="0" /> <rotate angle="304.5" x="0.848" y="1" z="-0.9692" /> <scale x="0.08976" y="0.06116" z="0.06929" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="215.6" x="0" y="1" z="0" /> <translate x="16.41" y="0.5946" z="0" /> <rotate angle="171" x="-0.5998" y="1" z="0.7287" /> <scale x="0.08071" y="0.07603" z="0.06801" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="282.8" x="0" y="1" z="0" /> <translate x="15.69" y="0.09838" z="0" /> <rotate angle="358.9" x="-0.4754" y="1" z="-0.1954" /> <scale x="0.08343" y="0.08989" z="0.1077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.5" x="0" y="1" z="0" /> <translate x="15.42" y="-0.4265" z="0" /> <rotate angle="104.6" x="-0.4539" y="1" z="-0.2959" /> <scale x="0.1317" y="0.07256" z="0.1238" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.4" x="0" y="1" z="0" /> <translate x="16.18" y="-0.3951" z="0" /> <rotate angle="228.9" x="0.7209" y="1" z="-0.5726" /> <scale x="0.09244" y="0.1069" z="0.1145" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="168.4" x="0" y="1" z="0" /> <translate x="16.32" y="0.3536" z="0" /> <rotate angle="181.7" x="0.6739" y="1" z="-0.7719" /> <scale x="0.03873" y="0.03384" z="0.04017" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="259.2" x="0" y="1" z="0" /> <translate x="15.46" y="0.3371" z="0" /> <rotate angle="49.25" x="0.9923" y="1" z="-0.5813" /> <scale x="0.05034" y="0.03445" z="0.0499" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="159.7" x="0" y="1" z="0" /> <translate x="16.11" y="0.1956" z="0" /> <rotate angle="29.8" x="-0.1398" y="1" z="0.2444" /> <scale x="0.07827" y="0.09453" z="0.09291" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="130" x="0" y="1" z="0" /> <translate x="16.36" y="-0.242" z="0" /> <rotate angle="191.6" x="-0.2343" y="1" z="-0.6286" /> <scale x="0.1475" y="0.07746" z="0.118" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.8" x="0" y="1" z="0" /> <translate x="15.14" y="0.5967" z="0" /> <rotate angle="347.7" x="0.3461" y="1" z="0.2931" /> <scale x="0.05236" y="0.055" z="0.05122" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="329" x="0" y="1" z="0" /> <translate x="16.07" y="-0.0273" z="0" /> <rotate angle="11.62" x="0.2802" y="1" z="-0.8545" /> <scale x="0.1367" y="0.06702" z="0.1407" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="272.2" x="0" y="1" z="0" /> <translate x="15.76" y="-0.3947" z="0" /> <rotate angle="138.2" x="0.1171" y="1" z="-0.1095" /> <scale x="0.06305" y="0.03655" z="0.06487" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="274.2" x="0" y="1" z="0" /> <translate x="15.61" y="-0.2522" z="0" /> <rotate angle="248.2" x="-0.7093" y="1" z="-0.6923" /> <scale x="0.05391" y="0.04956" z="0.06098" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="350.3" x="0" y="1" z="0" /> <translate x="16.18" y="-0.02124" z="0" /> <rotate angle="346.3" x="0.06775" y="1" z="-0.7218" /> <scale x="0.05817" y="0.04312" z="0.05086" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="4.176" x="0" y="1" z="0" /> <translate x="15.08" y="-0.4327" z="0" /> <rotate angle="130.9" x="0.872" y="1" z="0.5612" /> <scale x="0.08539" y="0.07229" z="0.08712" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.75" x="0" y="1" z="0" /> <translate x="16.08" y="0.1005" z="0" /> <rotate angle="106.5" x="-0.5519" y="1" z="-0.3122" /> <scale x="0.047" y="0.04101" z="0.04773" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="212.7" x="0" y="1" z="0" /> <translate x="16.02" y="-0.03737" z="0" /> <rotate angle="147.3" x="0.8925" y="1" z="0.1981" /> <scale x="0.04427" y="0.03078" z="0.03506" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="258.2" x="0" y="1" z="0" /> <translate x="14.99" y="-0.281" z="0" /> <rotate angle="18.23" x="0.9752" y="1" z="-0.9673" /> <scale x="0.0996" y="0.08412" z="0.1028" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277.2" x="0" y="1" z="0" /> <translate x="15.84" y="0.7642" z="0" /> <rotate angle="152.9" x="-0.7404" y="1" z="-0.3972" /> <scale x="0.08042" y="0.0921" z="0.08266" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="18.87" x="0" y="1" z="0" /> <translate x="15.98" y="-0.3685" z="0" /> <rotate angle="208.5" x="0.7302" y="1" z="0.2724" /> <scale x="0.04085" y="0.04398" z="0.04228" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="294.8" x="0" y="1" z="0" /> <translate x="16.76" y="0.006669" z="0" /> <rotate angle="31.08" x="-0.5458" y="1" z="0.7271" /> <scale x="0.1619" y="0.09436" z="0.1626" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="37.54" x="0" y="1" z="0" /> <translate x="16.62" y="0.2246" z="0" /> <rotate angle="206.8" x="0.1169" y="1" z="0.7257" /> <scale x="0.06981" y="0.03911" z="0.06011" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.61" x="0" y="1" z="0" /> <translate x="16.32" y="0.2556" z="0" /> <rotate angle="278.3" x="0.528" y="1" z="0.6486" /> <scale x="0.07213" y="0.04725" z="0.05245" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177.8" x="0" y="1" z="0" /> <translate x="14.93" y="-0.3397" z="0" /> <rotate angle="47.95" x="0.5522" y="1" z="-0.9602" /> <scale x="0.04344" y="0.02589" z="0.0452" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.4" x="0" y="1" z="0" /> <translate x="15.35" y="0.397" z="0" /> <rotate angle="106.2" x="-0.9262" y="1" z="-0.4405" /> <scale x="0.1046" y="0.06172" z="0.111" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="132.2" x="0" y="1" z="0" /> <translate x="16.09" y="-0.001977" z="0" /> <rotate angle="355.8" x="-0.8952" y="1" z="0.3725" /> <scale x="0.05716" y="0.0419" z="0.05277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="308.2" x="0" y="1" z="0" /> <translate x="15.26" y="-0.1987" z="0" /> <rotate angle="216.6" x="0.4922" y="1" z="-0.3162" /> <scale x="0.1212" y="0.1149" z="0.105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="96.43" x="0" y="1" z="0" /> <translate x="15.07" y="0.1228" z="0" /> <rotate angle="114.9" x="-0.7503" y="1" z="0.186" /> <scale x="0.09135" y="0.06566" z="0.08614" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="55.71" x="0" y="1" z="0" /> <translate x="15.33" y="-0.6719" z="0" /> <rotate angle="118.9" x="0.5946" y="1" z="0.2593" /> <scale x="0.08592" y="0.09737" z="0.1312" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.4" x="0" y="1" z="0" /> <translate x="16.71" y="0.8016" z="0" /> <rotate angle="37.65" x="-0.985" y="1" z="0.4464" /> <scale x="0.1093" y="0.09784" z="0.09771" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="169.1" x="0" y="1" z="0" /> <translate x="16.65" y="0.2644" z="0" /> <rotate angle="26.65" x="-0.4053" y="1" z="-0.1173" /> <scale x="0.0605" y="0.03526" z="0.04407" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="70.52" x="0" y="1" z="0" /> <translate x="16.27" y="-0.04645" z="0" /> <rotate angle="286.5" x="0.4565" y="1" z="-0.3652" /> <scale x="0.1299" y="0.08864" z="0.1248" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="207.1" x="0" y="1" z="0" /> <translate x="16.55" y="0.007137" z="0" /> <rotate angle="67.5" x="-0.7684" y="1" z="0.7759" /> <scale x="0.04346" y="0.02646" z="0.03963" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.5" x="0" y="1" z="0" /> <translate x="16.82" y="0.3298" z="0" /> <rotate angle="291.9" x="-0.6197" y="1" z="0.08102" /> <scale x="0.112" y="0.08447" z="0.116" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="97.07" x="0" y="1" z="0" /> <translate x="15.27" y="0.1221" z="0" /> <rotate angle="110.4" x="-0.2567" y="1" z="0.7679" /> <scale x="0.119" y="0.08306" z="0.09996" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="189.2" x="0" y="1" z="0" /> <translate x="15.88" y="0.6049" z="0" /> <rotate angle="23.56" x="-0.3881" y="1" z="0.1435" /> <scale x="0.07771" y="0.07211" z="0.09292" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="217.1" x="0" y="1" z="0" /> <translate x="15.43" y="0.409" z="0" /> <rotate angle="337.2" x="-0.3631" y="1" z="0.5406" /> <scale x="0.03788" y="0.05314" z="0.06142" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="306.7" x="0" y="1" z="0" /> <translate x="16.16" y="0.2001" z="0" /> <rotate angle="206.1" x="-0.6287" y="1" z="-0.5565" /> <scale x="0.03721" y="0.03227" z="0.04145" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="7.966" x="0" y="1" z="0" /> <translate x="15.7" y="0.1887" z="0" /> <rotate angle="208.1" x="-0.9177" y="1" z="0.09216" /> <scale x="0.05025" y="0.0288" z="0.04187" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.7" x="0" y="1" z="0" /> <translate x="15.38" y="0.1718" z="0" /> <rotate angle="184.2" x="0.3349" y="1" z="-0.1254" /> <scale x="0.1098" y="0.07977" z="0.08851" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="265.2" x="0" y="1" z="0" /> <translate x="16.4" y="0.003419" z="0" /> <rotate angle="21.37" x="-0.3788" y="1" z="-0.7051" /> <scale x="0.04275" y="0.0382" z="0.05514" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="192.7" x="0" y="1" z="0" /> <translate x="15.3" y="-0.3733" z="0" /> <rotate angle="300.2" x="-0.2168" y="1" z="0.8857" /> <scale x="0.08415" y="0.0847" z="0.1309" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="316.3" x="0" y="1" z="0" /> <translate x="16.02" y="-0.1107" z="0" /> <rotate angle="67.35" x="0.2317" y="1" z="-0.2189" /> <scale x="0.07507" y="0.08769" z="0.08544" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="20.39" x="0" y="1" z="0" /> <translate x="15.2" y="0.2006" z="0" /> <rotate angle="1.087" x="-0.3155" y="1" z="0.1999" /> <scale x="0.1037" y="0.1013" z="0.1189" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.86" x="0" y="1" z="0" /> <translate x="15.16" y="0.3099" z="0" /> <rotate angle="11.31" x="0.2988" y="1" z="0.3871" /> <scale x="0.09579" y="0.09884" z="0.08303" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="300.7" x="0" y="1" z="0" /> <translate x="15.12" y="-0.0005716" z="0" /> <rotate angle="50.78" x="-0.9132" y="1" z="-0.144" /> <scale x="0.05501" y="0.03975" z="0.04344" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="48.4" x="0" y="1" z="0" /> <translate x="14.96" y="0.4509" z="0" /> <rotate angle="150.5" x="0.8657" y="1" z="-0.8939" /> <scale x="0.089" y="0.09047" z="0.07133" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="53.66" x="0" y="1" z="0" /> <translate x="15.86" y="0.3067" z="0" /> <rotate angle="211.1" x="-0.1671" y="1" z="0.1132" /> <scale x="0.05302" y="0.06698" z="0.08406" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="180" x="0" y="1" z="0" /> <translate x="16.04" y="-0.2754" z="0" /> <rotate angle="179.4" x="-0.3512" y="1" z="0.08806" /> <scale x="0.07303" y="0.07236" z="0.1012" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.4" x="0" y="1" z="0" /> <translate x="15.26" y="0.581" z="0" /> <rotate angle="273.5" x="-0.6582" y="1" z="-0.6328" /> <scale x="0.1133" y="0.09192" z="0.1211" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175.8" x="0" y="1" z="0" /> <translate x="14.93" y="-0.1681" z="0" /> <rotate angle="100.8" x="0.2758" y="1" z="0.01992" /> <scale x="0.05323" y="0.05549" z="0.06179" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.711" x="0" y="1" z="0" /> <translate x="15.78" y="0.07315" z="0" /> <rotate angle="185" x="-0.2391" y="1" z="-0.1097" /> <scale x="0.1222" y="0.1018" z="0.07329" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="295" x="0" y="1" z="0" /> <translate x="15.77" y="-0.569" z="0" /> <rotate angle="135.4" x="-0.6189" y="1" z="0.545" /> <scale x="0.1242" y="0.09586" z="0.08993" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241.6" x="0" y="1" z="0" /> <translate x="15.17" y="-0.1578" z="0" /> <rotate angle="131.9" x="0.0613" y="1" z="-0.1641" /> <scale x="0.1128" y="0.08654" z="0.0853" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="350.8" x="0" y="1" z="0" /> <translate x="16.6" y="1.192" z="0" /> <rotate angle="216.3" x="-0.2026" y="1" z="-0.5816" /> <scale x="0.06275" y="0.03685" z="0.04241" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="351" x="0" y="1" z="0" /> <translate x="15.27" y="-0.9428" z="0" /> <rotate angle="163.5" x="-0.1921" y="1" z="-0.721" /> <scale x="0.0445" y="0.04423" z="0.05627" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="287.1" x="0" y="1" z="0" /> <translate x="16.42" y="0.1046" z="0" /> <rotate angle="224.3" x="-0.2107" y="1" z="-0.9912" /> <scale x="0.1102" y="0.08334" z="0.138" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.6" x="0" y="1" z="0" /> <translate x="16.31" y="0.5097" z="0" /> <rotate angle="45.09" x="0.3518" y="1" z="0.3707" /> <scale x="0.0562" y="0.05161" z="0.05165" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="219" x="0" y="1" z="0" /> <translate x="16.71" y="-0.2888" z="0" /> <rotate angle="132.6" x="0.648" y="1" z="0.4859" /> <scale x="0.09792" y="0.05908" z="0.06816" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="67.39" x="0" y="1" z="0" /> <translate x="16.53" y="0.3023" z="0" /> <rotate angle="221.9" x="-0.5362" y="1" z="-0.9981" /> <scale x="0.1163" y="0.118" z="0.1438" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="312.6" x="0" y="1" z="0" /> <translate x="15.56" y="0.3048" z="0" /> <rotate angle="339.1" x="0.8391" y="1" z="0.7594" /> <scale x="0.1335" y="0.1043" z="0.1396" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="115.8" x="0" y="1" z="0" /> <translate x="16.74" y="-0.6157" z="0" /> <rotate angle="343.4" x="-0.3378" y="1" z="-0.8677" /> <scale x="0.0391" y="0.04568" z="0.04961" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="53.94" x="0" y="1" z="0" /> <translate x="16.67" y="0.1326" z="0" /> <rotate angle="71.73" x="-0.02704" y="1" z="-0.04333" /> <scale x="0.07134" y="0.09634" z="0.08599" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="175.6" x="0" y="1" z="0" /> <translate x="16.34" y="-0.3456" z="0" /> <rotate angle="322.9" x="0.4784" y="1" z="0.4566" /> <scale x="0.06661" y="0.04131" z="0.05316" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="285.7" x="0" y="1" z="0" /> <translate x="15.75" y="-0.2429" z="0" /> <rotate angle="339.9" x="0.4192" y="1" z="0.8445" /> <scale x="0.09357" y="0.1024" z="0.1146" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="148.8" x="0" y="1" z="0" /> <translate x="15.82" y="0.3495" z="0" /> <rotate angle="225.3" x="0.1374" y="1" z="0.4743" /> <scale x="0.05149" y="0.04529" z="0.05172" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="270.2" x="0" y="1" z="0" /> <translate x="16.84" y="-0.4768" z="0" /> <rotate angle="119.6" x="0.01722" y="1" z="-0.111" /> <scale x="0.08644" y="0.06452" z="0.07763" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197" x="0" y="1" z="0" /> <translate x="16.24" y="-0.08361" z="0" /> <rotate angle="219.1" x="0.164" y="1" z="-0.09825" /> <scale x="0.1353" y="0.1284" z="0.1147" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="165.4" x="0" y="1" z="0" /> <translate x="15.37" y="0.1372" z="0" /> <rotate angle="340.6" x="-0.3294" y="1" z="0.1566" /> <scale x="0.1112" y="0.08314" z="0.09955" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="149.7" x="0" y="1" z="0" /> <translate x="16.22" y="-0.01571" z="0" /> <rotate angle="234.1" x="-0.9959" y="1" z="0.03747" /> <scale x="0.0919" y="0.05792" z="0.06455" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="100.5" x="0" y="1" z="0" /> <translate x="16.38" y="-0.05016" z="0" /> <rotate angle="299.6" x="0.9112" y="1" z="0.1134" /> <scale x="0.0488" y="0.04661" z="0.06098" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="16.69" x="0" y="1" z="0" /> <translate x="16.23" y="0.0986" z="0" /> <rotate angle="87.82" x="0.3566" y="1" z="0.8944" /> <scale x="0.07647" y="0.04816" z="0.06746" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="132.4" x="0" y="1" z="0" /> <translate x="15.91" y="-0.39" z="0" /> <rotate angle="179" x="0.2586" y="1" z="0.1117" /> <scale x="0.06218" y="0.06224" z="0.06401" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="350.3" x="0" y="1" z="0" /> <translate x="15.6" y="-0.4492" z="0" /> <rotate angle="21.59" x="-0.6533" y="1" z="-0.5283" /> <scale x="0.05599" y="0.05689" z="0.07197" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.7" x="0" y="1" z="0" /> <translate x="16.28" y="0.3131" z="0" /> <rotate angle="93.77" x="0.8635" y="1" z="-0.7179" /> <scale x="0.1401" y="0.08713" z="0.1404" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="141.7" x="0" y="1" z="0" /> <translate x="15.51" y="0.5334" z="0" /> <rotate angle="105.2" x="0.1742" y="1" z="-0.9057" /> <scale x="0.1319" y="0.09253" z="0.1164" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="260" x="0" y="1" z="0" /> <translate x="16.81" y="-0.3764" z="0" /> <rotate angle="175.5" x="0.3824" y="1" z="0.4929" /> <scale x="0.08597" y="0.09001" z="0.07677" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="110.5" x="0" y="1" z="0" /> <translate x="15.14" y="0.105" z="0" /> <rotate angle="317.1" x="0.6302" y="1" z="0.01268" /> <scale x="0.07914" y="0.0949" z="0.07263" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="320.5" x="0" y="1" z="0" /> <translate x="16.46" y="-0.1272" z="0" /> <rotate angle="252.6" x="0.8909" y="1" z="-0.2344" /> <scale x="0.03701" y="0.03069" z="0.05312" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="130.8" x="0" y="1" z="0" /> <translate x="16.62" y="-0.2396" z="0" /> <rotate angle="148.7" x="0.5962" y="1" z="-0.5842" /> <scale x="0.1432" y="0.06716" z="0.1416" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195" x="0" y="1" z="0" /> <translate x="16.4" y="-0.101" z="0" /> <rotate angle="203.5" x="0.2434" y="1" z="-0.5555" /> <scale x="0.05994" y="0.02985" z="0.0572" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="284" x="0" y="1" z="0" /> <translate x="16.42" y="-0.5299" z="0" /> <rotate angle="83.69" x="-0.2529" y="1" z="-0.576" /> <scale x="0.07852" y="0.04783" z="0.07591" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.35" x="0" y="1" z="0" /> <translate x="15.18" y="0.2416" z="0" /> <rotate angle="186.4" x="-0.4525" y="1" z="-0.1649" /> <scale x="0.06368" y="0.08064" z="0.09017" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="327.8" x="0" y="1" z="0" /> <translate x="15.75" y="0.3462" z="0" /> <rotate angle="24.53" x="0.4172" y="1" z="-0.758" /> <scale x="0.1069" y="0.06476" z="0.1033" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="98.39" x="0" y="1" z="0" /> <translate x="15.07" y="0.5431" z="0" /> <rotate angle="323.6" x="0.4429" y="1" z="-0.9965" /> <scale x="0.1113" y="0.07181" z="0.1127" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="355.5" x="0" y="1" z="0" /> <translate x="16.8" y="-0.5034" z="0" /> <rotate angle="1.437" x="-0.112" y="1" z="-0.9649" /> <scale x="0.06629" y="0.08228" z="0.09989" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.28" x="0" y="1" z="0" /> <translate x="16.26" y="0.02987" z="0" /> <rotate angle="98.37" x="0.8251" y="1" z="-0.969" /> <scale x="0.04674" y="0.03738" z="0.05592" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.79" x="0" y="1" z="0" /> <translate x="16.15" y="-0.309" z="0" /> <rotate angle="287.5" x="-0.5206" y="1" z="0.2791" /> <scale x="0.0602" y="0.06061" z="0.06973" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="242.9" x="0" y="1" z="0" /> <translate x="15.73" y="0.4157" z="0" /> <rotate angle="344.8" x="-0.6815" y="1" z="-0.9367" /> <scale x="0.042" y="0.04825" z="0.04005" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.2" x="0" y="1" z="0" /> <translate x="16.58" y="0.1216" z="0" /> <rotate angle="228.1" x="-0.3923" y="1" z="-0.06362" /> <scale x="0.1042" y="0.08906" z="0.1092" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="234.8" x="0" y="1" z="0" /> <translate x="15.45" y="0.3385" z="0" /> <rotate angle="213.7" x="0.3505" y="1" z="0.9524" /> <scale x="0.06928" y="0.07626" z="0.1191" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="73.05" x="0" y="1" z="0" /> <translate x="15.69" y="0.3809" z="0" /> <rotate angle="236.6" x="-0.3205" y="1" z="0.4201" /> <scale x="0.06606" y="0.0445" z="0.06528" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="97.46" x="0" y="1" z="0" /> <translate x="15.91" y="-0.4226" z="0" /> <rotate angle="34.36" x="0.05215" y="1" z="-0.815" /> <scale x="0.07158" y="0.05075" z="0.06685" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="226.8" x="0" y="1" z="0" /> <translate x="16.48" y="-0.434" z="0" /> <rotate angle="352.7" x="0.6846" y="1" z="0.3713" /> <scale x="0.07155" y="0.06332" z="0.07716" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="125.7" x="0" y="1" z="0" /> <translate x="15.01" y="-0.1101" z="0" /> <rotate angle="173.6" x="-0.3195" y="1" z="-0.3164" /> <scale x="0.1128" y="0.09761" z="0.07607" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="92.69" x="0" y="1" z="0" /> <translate x="16.56" y="-0.2236" z="0" /> <rotate angle="228" x="-0.7518" y="1" z="-0.3226" /> <scale x="0.08344" y="0.05241" z="0.08372" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="95.95" x="0" y="1" z="0" /> <translate x="16" y="0.8768" z="0" /> <rotate angle="323.8" x="-0.1201" y="1" z="-0.251" /> <scale x="0.09417" y="0.04604" z="0.08629" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="224.1" x="0" y="1" z="0" /> <translate x="15.51" y="0.4791" z="0" /> <rotate angle="165.5" x="0.5909" y="1" z="0.479" /> <scale x="0.0776" y="0.0533" z="0.06211" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.3" x="0" y="1" z="0" /> <translate x="15.52" y="-0.09992" z="0" /> <rotate angle="117.3" x="-0.5638" y="1" z="-0.499" /> <scale x="0.05979" y="0.06736" z="0.06995" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.61" x="0" y="1" z="0" /> <translate x="16.67" y="0.06335" z="0" /> <rotate angle="215.5" x="-0.6598" y="1" z="0.3608" /> <scale x="0.08319" y="0.05889" z="0.103" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.3821" x="0" y="1" z="0" /> <translate x="16.89" y="-0.01413" z="0" /> <rotate angle="208.8" x="-0.6059" y="1" z="0.3031" /> <scale x="0.09794" y="0.07151" z="0.0921" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="208.2" x="0" y="1" z="0" /> <translate x="15.2" y="-0.2422" z="0" /> <rotate angle="229.6" x="-0.7916" y="1" z="0.7565" /> <scale x="0.04581" y="0.04362" z="0.04045" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="319.5" x="0" y="1" z="0" /> <translate x="15.5" y="-0.1123" z="0" /> <rotate angle="42.11" x="0.6535" y="1" z="0.4766" /> <scale x="0.09683" y="0.04877" z="0.0688" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.49" x="0" y="1" z="0" /> <translate x="16.22" y="-0.5633" z="0" /> <rotate angle="201.6" x="-0.3615" y="1" z="-0.2663" /> <scale x="0.08952" y="0.06595" z="0.08945" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="58.74" x="0" y="1" z="0" /> <translate x="16.16" y="0.108" z="0" /> <rotate angle="13.32" x="0.4874" y="1" z="-0.7322" /> <scale x="0.08685" y="0.06253" z="0.06859" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.5" x="0" y="1" z="0" /> <translate x="15.92" y="-0.2278" z="0" /> <rotate angle="244.3" x="0.2795" y="1" z="0.9017" /> <scale x="0.06058" y="0.04562" z="0.04819" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="120.9" x="0" y="1" z="0" /> <translate x="16.45" y="-0.3253" z="0" /> <rotate angle="35.67" x="0.6481" y="1" z="-0.7777" /> <scale x="0.0383" y="0.0334" z="0.03149" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="201.7" x="0" y="1" z="0" /> <translate x="15.38" y="-0.3191" z="0" /> <rotate angle="100.1" x="0.8893" y="1" z="-0.07968" /> <scale x="0.08171" y="0.06173" z="0.08512" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.7" x="0" y="1" z="0" /> <translate x="16.38" y="0.2965" z="0" /> <rotate angle="284.9" x="0.6299" y="1" z="0.2108" /> <scale x="0.1376" y="0.08862" z="0.126" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="321.9" x="0" y="1" z="0" /> <translate x="16.39" y="0.496" z="0" /> <rotate angle="135.9" x="0.8463" y="1" z="0.5877" /> <scale x="0.06855" y="0.06964" z="0.09347" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="250.5" x="0" y="1" z="0" /> <translate x="15.58" y="-0.0457" z="0" /> <rotate angle="291.5" x="-0.6187" y="1" z="-0.6581" /> <scale x="0.09949" y="0.07012" z="0.08016" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.3" x="0" y="1" z="0" /> <translate x="15.01" y="0.286" z="0" /> <rotate angle="177.7" x="-0.06322" y="1" z="-0.9633" /> <scale x="0.06281" y="0.0721" z="0.0789" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.7" x="0" y="1" z="0" /> <translate x="16.79" y="0.451" z="0" /> <rotate angle="318.7" x="-0.7064" y="1" z="0.9891" /> <scale x="0.1338" y="0.1089" z="0.1376" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="354.5" x="0" y="1" z="0" /> <translate x="16.19" y="0.02302" z="0" /> <rotate angle="169.7" x="0.9822" y="1" z="0.4106" /> <scale x="0.1019" y="0.09197" z="0.09109" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="165.5" x="0" y="1" z="0" /> <translate x="15.53" y="0.08773" z="0" /> <rotate angle="213.7" x="-0.1722" y="1" z="-0.004066" /> <scale x="0.06551" y="0.05464" z="0.06221" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="174.9" x="0" y="1" z="0" /> <translate x="16.59" y="0.3606" z="0" /> <rotate angle="58.63" x="-0.3709" y="1" z="-0.7219" /> <scale x="0.1267" y="0.1089" z="0.1062" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="275.6" x="0" y="1" z="0" /> <translate x="16.73" y="-0.1542" z="0" /> <rotate angle="357.6" x="0.5062" y="1" z="0.9254" /> <scale x="0.0602" y="0.04295" z="0.04076" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="354" x="0" y="1" z="0" /> <translate x="16.47" y="-0.1916" z="0" /> <rotate angle="193.4" x="0.2758" y="1" z="-0.6972" /> <scale x="0.1565" y="0.08206" z="0.1123" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="97.82" x="0" y="1" z="0" /> <translate x="16.44" y="0.3889" z="0" /> <rotate angle="138.4" x="0.3272" y="1" z="0.6249" /> <scale x="0.1518" y="0.119" z="0.1008" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="299.4" x="0" y="1" z="0" /> <translate x="15.14" y="-0.08276" z="0" /> <rotate angle="184" x="-0.7477" y="1" z="0.319" /> <scale x="0.07222" y="0.07313" z="0.07383" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="146.9" x="0" y="1" z="0" /> <translate x="16.52" y="-0.478" z="0" /> <rotate angle="304.2" x="-0.9469" y="1" z="-0.6385" /> <scale x="0.03797" y="0.04055" z="0.05077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="88.38" x="0" y="1" z="0" /> <translate x="15.77" y="0.9556" z="0" /> <rotate angle="276.2" x="0.1121" y="1" z="-0.7841" /> <scale x="0.1251" y="0.07914" z="0.1062" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="129.7" x="0" y="1" z="0" /> <translate x="14.95" y="-0.2442" z="0" /> <rotate angle="32.19" x="-0.7369" y="1" z="-0.1439" /> <scale x="0.06064" y="0.06349" z="0.05033" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="156.6" x="0" y="1" z="0" /> <translate x="16.76" y="0.0698" z="0" /> <rotate angle="299.7" x="-0.5506" y="1" z="0.5302" /> <scale x="0.09078" y="0.06879" z="0.1084" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="131.1" x="0" y="1" z="0" /> <translate x="16.81" y="0.2082" z="0" /> <rotate angle="326" x="-0.03724" y="1" z="0.1287" /> <scale x="0.1186" y="0.08495" z="0.1137" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178.1" x="0" y="1" z="0" /> <translate x="14.95" y="-0.0597" z="0" /> <rotate angle="204.4" x="-0.4894" y="1" z="0.3696" /> <scale x="0.0826" y="0.1039" z="0.07627" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="225.2" x="0" y="1" z="0" /> <translate x="16.39" y="0.4411" z="0" /> <rotate angle="142.7" x="-0.585" y="1" z="0.04843" /> <scale x="0.04229" y="0.04008" z="0.06345" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="113.6" x="0" y="1" z="0" /> <translate x="15.06" y="-0.9422" z="0" /> <rotate angle="121.6" x="-0.7653" y="1" z="0.6913" /> <scale x="0.1097" y="0.1056" z="0.08592" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="160.9" x="0" y="1" z="0" /> <translate x="16.11" y="0.358" z="0" /> <rotate angle="118.5" x="0.02749" y="1" z="-0.05857" /> <scale x="0.08411" y="0.05204" z="0.09671" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="123.6" x="0" y="1" z="0" /> <translate x="15.01" y="0.1184" z="0" /> <rotate angle="48.05" x="-0.6127" y="1" z="-0.3604" /> <scale x="0.05433" y="0.04317" z="0.04651" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.25" x="0" y="1" z="0" /> <translate x="15.58" y="-0.06254" z="0" /> <rotate angle="25.25" x="0.525" y="1" z="0.456" /> <scale x="0.1195" y="0.1154" z="0.102" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="294.2" x="0" y="1" z="0" /> <translate x="15.64" y="0.3047" z="0" /> <rotate angle="203.7" x="0.2302" y="1" z="-0.07216" /> <scale x="0.08608" y="0.1007" z="0.1264" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="154.7" x="0" y="1" z="0" /> <translate x="15.85" y="-0.5278" z="0" /> <rotate angle="253.7" x="-0.9872" y="1" z="0.7567" /> <scale x="0.07264" y="0.05309" z="0.05638" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.78" x="0" y="1" z="0" /> <translate x="15.24" y="-0.4249" z="0" /> <rotate angle="335.2" x="0.2922" y="1" z="-0.2782" /> <scale x="0.1028" y="0.07706" z="0.1063" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="341.4" x="0" y="1" z="0" /> <translate x="15.39" y="0.4719" z="0" /> <rotate angle="75.71" x="-0.4645" y="1" z="0.8845" /> <scale x="0.1322" y="0.08517" z="0.1245" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="306.4" x="0" y="1" z="0" /> <translate x="16.79" y="0.3192" z="0" /> <rotate angle="333.8" x="0.4906" y="1" z="0.8791" /> <scale x="0.101" y="0.0668" z="0.08415" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="54.45" x="0" y="1" z="0" /> <translate x="15.73" y="0.6957" z="0" /> <rotate angle="37.96" x="-0.0836" y="1" z="-0.9765" /> <scale x="0.14" y="0.08025" z="0.1283" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="155.8" x="0" y="1" z="0" /> <translate x="15.29" y="-0.3963" z="0" /> <rotate angle="336.2" x="-0.3873" y="1" z="-0.3326" /> <scale x="0.0847" y="0.06688" z="0.09446" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="151" x="0" y="1" z="0" /> <translate x="15.41" y="0.3441" z="0" /> <rotate angle="273.8" x="-0.8156" y="1" z="0.9834" /> <scale x="0.1086" y="0.07154" z="0.08642" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="52.08" x="0" y="1" z="0" /> <translate x="15.32" y="-0.5172" z="0" /> <rotate angle="183.6" x="-0.7503" y="1" z="0.09222" /> <scale x="0.1352" y="0.07184" z="0.137" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.33" x="0" y="1" z="0" /> <translate x="16.19" y="-0.4604" z="0" /> <rotate angle="312.7" x="0.6747" y="1" z="-0.008452" /> <scale x="0.1495" y="0.1068" z="0.1397" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="338.6" x="0" y="1" z="0" /> <translate x="16.82" y="-0.479" z="0" /> <rotate angle="152.1" x="-0.003576" y="1" z="-0.5838" /> <scale x="0.04776" y="0.04884" z="0.05932" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="150.3" x="0" y="1" z="0" /> <translate x="16.09" y="0.009176" z="0" /> <rotate angle="99.41" x="0.4763" y="1" z="-0.5414" /> <scale x="0.04067" y="0.03906" z="0.0573" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="109.2" x="0" y="1" z="0" /> <translate x="16.6" y="-0.5476" z="0" /> <rotate angle="169.2" x="0.08205" y="1" z="-0.7502" /> <scale x="0.06945" y="0.0473" z="0.04125" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.3" x="0" y="1" z="0" /> <translate x="15.87" y="-0.7783" z="0" /> <rotate angle="55.9" x="0.1676" y="1" z="0.494" /> <scale x="0.09259" y="0.05364" z="0.08582" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.8" x="0" y="1" z="0" /> <translate x="15" y="0.1308" z="0" /> <rotate angle="307.3" x="-0.6709" y="1" z="0.973" /> <scale x="0.08477" y="0.1055" z="0.09442" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="193.6" x="0" y="1" z="0" /> <translate x="15.34" y="0.5324" z="0" /> <rotate angle="305.5" x="0.4743" y="1" z="0.4219" /> <scale x="0.1006" y="0.07282" z="0.1137" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="22.48" x="0" y="1" z="0" /> <translate x="15.82" y="-0.3147" z="0" /> <rotate angle="0.9961" x="-0.3859" y="1" z="-0.4296" /> <scale x="0.06752" y="0.0574" z="0.07014" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="151.8" x="0" y="1" z="0" /> <translate x="15.47" y="0.08834" z="0" /> <rotate angle="238.9" x="0.7922" y="1" z="0.7702" /> <scale x="0.1035" y="0.05781" z="0.1075" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="271.1" x="0" y="1" z="0" /> <translate x="16.73" y="0.2322" z="0" /> <rotate angle="98.96" x="0.2928" y="1" z="-0.733" /> <scale x="0.06197" y="0.04275" z="0.04597" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="37.43" x="0" y="1" z="0" /> <translate x="16.59" y="0.035" z="0" /> <rotate angle="54.79" x="0.1546" y="1" z="-0.1191" /> <scale x="0.0407" y="0.04713" z="0.07482" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="262.2" x="0" y="1" z="0" /> <translate x="16.08" y="-0.08063" z="0" /> <rotate angle="39.09" x="-0.9795" y="1" z="0.6242" /> <scale x="0.08089" y="0.105" z="0.124" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.4" x="0" y="1" z="0" /> <translate x="15.66" y="0.4461" z="0" /> <rotate angle="157.1" x="-0.3103" y="1" z="0.698" /> <scale x="0.06239" y="0.06835" z="0.07986" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="133" x="0" y="1" z="0" /> <translate x="15.09" y="-0.2147" z="0" /> <rotate angle="315.3" x="0.9682" y="1" z="-0.1663" /> <scale x="0.07525" y="0.05052" z="0.057" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="50.08" x="0" y="1" z="0" /> <translate x="15.54" y="0.5429" z="0" /> <rotate angle="358.1" x="-0.6527" y="1" z="-0.08126" /> <scale x="0.0929" y="0.08943" z="0.1257" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="232.9" x="0" y="1" z="0" /> <translate x="15.79" y="0.4602" z="0" /> <rotate angle="142.3" x="-0.4078" y="1" z="-0.1679" /> <scale x="0.08534" y="0.06691" z="0.09145" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="281.1" x="0" y="1" z="0" /> <translate x="15.21" y="-0.2507" z="0" /> <rotate angle="256" x="-0.5285" y="1" z="0.4703" /> <scale x="0.08706" y="0.09129" z="0.1579" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="180.6" x="0" y="1" z="0" /> <translate x="15.09" y="0.04326" z="0" /> <rotate angle="349.5" x="0.7786" y="1" z="0.1007" /> <scale x="0.03587" y="0.03526" z="0.0467" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="240.1" x="0" y="1" z="0" /> <translate x="16.14" y="0.1291" z="0" /> <rotate angle="145.4" x="-0.4069" y="1" z="0.1964" /> <scale x="0.08171" y="0.06798" z="0.08463" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="14.46" x="0" y="1" z="0" /> <translate x="15.53" y="-0.311" z="0" /> <rotate angle="224.6" x="-0.9486" y="1" z="0.8491" /> <scale x="0.1111" y="0.08642" z="0.09052" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="239.7" x="0" y="1" z="0" /> <translate x="16.48" y="0.284" z="0" /> <rotate angle="348.8" x="-0.589" y="1" z="-0.7325" /> <scale x="0.08062" y="0.06047" z="0.05317" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="201.9" x="0" y="1" z="0" /> <translate x="15.78" y="0.2241" z="0" /> <rotate angle="114.3" x="-0.6969" y="1" z="0.412" /> <scale x="0.09161" y="0.1212" z="0.142" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.28" x="0" y="1" z="0" /> <translate x="15.48" y="0.2815" z="0" /> <rotate angle="227.4" x="0.5711" y="1" z="0.6613" /> <scale x="0.1562" y="0.1061" z="0.1407" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347" x="0" y="1" z="0" /> <translate x="16.79" y="0.1608" z="0" /> <rotate angle="234.4" x="-0.9059" y="1" z="0.7519" /> <scale x="0.08995" y="0.04962" z="0.05442" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="352.2" x="0" y="1" z="0" /> <translate x="16.5" y="-0.02063" z="0" /> <rotate angle="56.81" x="-0.2902" y="1" z="-0.297" /> <scale x="0.04341" y="0.04167" z="0.03667" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="120.1" x="0" y="1" z="0" /> <translate x="15.55" y="0.429" z="0" /> <rotate angle="117.1" x="0.8068" y="1" z="0.5485" /> <scale x="0.05034" y="0.03695" z="0.0495" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.9" x="0" y="1" z="0" /> <translate x="15.67" y="0.2249" z="0" /> <rotate angle="29.97" x="0.8379" y="1" z="0.5819" /> <scale x="0.0807" y="0.04829" z="0.07737" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.85" x="0" y="1" z="0" /> <translate x="15.32" y="-0.2995" z="0" /> <rotate angle="81.18" x="-0.1805" y="1" z="-0.8978" /> <scale x="0.1024" y="0.07611" z="0.09431" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="24.07" x="0" y="1" z="0" /> <translate x="15.37" y="0.2548" z="0" /> <rotate angle="253.7" x="0.6403" y="1" z="0.1184" /> <scale x="0.05284" y="0.04845" z="0.07494" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="274.1" x="0" y="1" z="0" /> <translate x="16.16" y="0.04293" z="0" /> <rotate angle="131" x="-0.1322" y="1" z="-0.6898" /> <scale x="0.03749" y="0.02658" z="0.0453" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349" x="0" y="1" z="0" /> <translate x="15.45" y="0.2155" z="0" /> <rotate angle="4.152" x="0.8974" y="1" z="-0.757" /> <scale x="0.05577" y="0.06024" z="0.06571" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="312.4" x="0" y="1" z="0" /> <translate x="16.87" y="0.2597" z="0" /> <rotate angle="285.4" x="0.3897" y="1" z="-0.7605" /> <scale x="0.1034" y="0.05371" z="0.07319" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="96.17" x="0" y="1" z="0" /> <translate x="15.05" y="0.13" z="0" /> <rotate angle="192.9" x="-0.9845" y="1" z="0.4369" /> <scale x="0.07429" y="0.05718" z="0.06124" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="344.7" x="0" y="1" z="0" /> <translate x="15.23" y="-0.4842" z="0" /> <rotate angle="118.5" x="0.5041" y="1" z="-0.281" /> <scale x="0.08365" y="0.06921" z="0.09218" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="280.3" x="0" y="1" z="0" /> <translate x="15.91" y="-0.664" z="0" /> <rotate angle="280.4" x="-0.6069" y="1" z="-0.669" /> <scale x="0.05588" y="0.04131" z="0.04121" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="48.85" x="0" y="1" z="0" /> <translate x="16.46" y="-0.3301" z="0" /> <rotate angle="177.5" x="-0.9232" y="1" z="-0.4253" /> <scale x="0.09275" y="0.08225" z="0.09452" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="344.9" x="0" y="1" z="0" /> <translate x="15.54" y="-0.1484" z="0" /> <rotate angle="283.1" x="-0.3994" y="1" z="-0.5408" /> <scale x="0.08781" y="0.07191" z="0.08558" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="165.6" x="0" y="1" z="0" /> <translate x="16.48" y="-0.4636" z="0" /> <rotate angle="60.16" x="0.1448" y="1" z="-0.43" /> <scale x="0.05963" y="0.06661" z="0.1049" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.1" x="0" y="1" z="0" /> <translate x="16.43" y="-0.1025" z="0" /> <rotate angle="78.52" x="-0.05466" y="1" z="0.5725" /> <scale x="0.1036" y="0.04905" z="0.07086" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.1" x="0" y="1" z="0" /> <translate x="16.07" y="0.1895" z="0" /> <rotate angle="6.98" x="0.9395" y="1" z="0.01073" /> <scale x="0.06131" y="0.0541" z="0.05409" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347.7" x="0" y="1" z="0" /> <translate x="16.12" y="-0.1183" z="0" /> <rotate angle="108.6" x="-0.1552" y="1" z="-0.8158" /> <scale x="0.1435" y="0.1029" z="0.08815" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170" x="0" y="1" z="0" /> <translate x="15.84" y="0.1843" z="0" /> <rotate angle="295.8" x="-0.3924" y="1" z="-0.5345" /> <scale x="0.05924" y="0.05723" z="0.07143" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172.1" x="0" y="1" z="0" /> <translate x="16.77" y="0.03264" z="0" /> <rotate angle="206.3" x="-0.9822" y="1" z="-0.3929" /> <scale x="0.08241" y="0.09376" z="0.1504" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="270.1" x="0" y="1" z="0" /> <translate x="16.26" y="0.1337" z="0" /> <rotate angle="46.98" x="-0.3773" y="1" z="-0.2012" /> <scale x="0.04662" y="0.03781" z="0.03811" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="343.2" x="0" y="1" z="0" /> <translate x="15.55" y="0.05579" z="0" /> <rotate angle="250.2" x="0.2138" y="1" z="-0.4244" /> <scale x="0.06484" y="0.05121" z="0.07175" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="261.9" x="0" y="1" z="0" /> <translate x="16.31" y="-0.0446" z="0" /> <rotate angle="343.7" x="0.7549" y="1" z="0.3142" /> <scale x="0.1313" y="0.07495" z="0.1378" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.33" x="0" y="1" z="0" /> <translate x="16.63" y="-0.5647" z="0" /> <rotate angle="320.7" x="-0.8287" y="1" z="-0.08456" /> <scale x="0.1021" y="0.07516" z="0.1556" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="308.8" x="0" y="1" z="0" /> <translate x="16.13" y="0.02293" z="0" /> <rotate angle="56.36" x="0.9242" y="1" z="0.1686" /> <scale x="0.1129" y="0.05319" z="0.08028" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="94.24" x="0" y="1" z="0" /> <translate x="16.64" y="0.3444" z="0" /> <rotate angle="82.98" x="0.4059" y="1" z="0.6578" /> <scale x="0.1041" y="0.1101" z="0.1628" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="311.3" x="0" y="1" z="0" /> <translate x="15.43" y="-0.2063" z="0" /> <rotate angle="106.9" x="0.7615" y="1" z="-0.4695" /> <scale x="0.05729" y="0.05984" z="0.09077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="169.1" x="0" y="1" z="0" /> <translate x="16.22" y="0.3156" z="0" /> <rotate angle="284.3" x="-0.4651" y="1" z="0.7267" /> <scale x="0.06735" y="0.06512" z="0.08487" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="275.1" x="0" y="1" z="0" /> <translate x="16.08" y="-0.7727" z="0" /> <rotate angle="150.6" x="0.5228" y="1" z="0.1759" /> <scale x="0.07955" y="0.04401" z="0.0802" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="128.9" x="0" y="1" z="0" /> <translate x="15.53" y="-0.1887" z="0" /> <rotate angle="190.1" x="-0.3584" y="1" z="-0.6474" /> <scale x="0.06857" y="0.04294" z="0.07924" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="99.51" x="0" y="1" z="0" /> <translate x="15.69" y="-0.003234" z="0" /> <rotate angle="328.5" x="0.8973" y="1" z="0.4046" /> <scale x="0.04625" y="0.05149" z="0.06595" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347.6" x="0" y="1" z="0" /> <translate x="16.18" y="-0.1795" z="0" /> <rotate angle="159.3" x="0.3689" y="1" z="0.9999" /> <scale x="0.1262" y="0.09629" z="0.1268" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="260" x="0" y="1" z="0" /> <translate x="16.61" y="0.1144" z="0" /> <rotate angle="297.2" x="-0.1319" y="1" z="-0.5695" /> <scale x="0.1222" y="0.1123" z="0.1079" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.8" x="0" y="1" z="0" /> <translate x="16.49" y="-0.2591" z="0" /> <rotate angle="295.5" x="-0.9465" y="1" z="0.5897" /> <scale x="0.07669" y="0.0551" z="0.07011" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="307.3" x="0" y="1" z="0" /> <translate x="15.18" y="-0.2978" z="0" /> <rotate angle="334.8" x="-0.6136" y="1" z="-0.01075" /> <scale x="0.05396" y="0.03119" z="0.04517" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="21.59" x="0" y="1" z="0" /> <translate x="16.64" y="0.2403" z="0" /> <rotate angle="262.7" x="-0.9331" y="1" z="-0.4037" /> <scale x="0.08805" y="0.1028" z="0.132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238.4" x="0" y="1" z="0" /> <translate x="16.57" y="-0.2878" z="0" /> <rotate angle="102.5" x="-0.598" y="1" z="0.7415" /> <scale x="0.09377" y="0.06596" z="0.08849" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="199.3" x="0" y="1" z="0" /> <translate x="15.54" y="-0.08884" z="0" /> <rotate angle="139.3" x="-0.2681" y="1" z="-0.9101" /> <scale x="0.06882" y="0.06759" z="0.07885" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="318.5" x="0" y="1" z="0" /> <translate x="15.51" y="0.3046" z="0" /> <rotate angle="243.6" x="0.8857" y="1" z="0.0664" /> <scale x="0.1359" y="0.0807" z="0.09755" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="232.7" x="0" y="1" z="0" /> <translate x="15.12" y="-0.1474" z="0" /> <rotate angle="89.28" x="0.05322" y="1" z="-0.7982" /> <scale x="0.09175" y="0.08842" z="0.1188" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="115.4" x="0" y="1" z="0" /> <translate x="16.06" y="0.3559" z="0" /> <rotate angle="296.2" x="-0.8681" y="1" z="0.03354" /> <scale x="0.09344" y="0.1054" z="0.1256" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="52.04" x="0" y="1" z="0" /> <translate x="16.45" y="-0.1109" z="0" /> <rotate angle="278.6" x="-0.3223" y="1" z="0.7226" /> <scale x="0.1598" y="0.09761" z="0.1071" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="100" x="0" y="1" z="0" /> <translate x="16.61" y="-0.2278" z="0" /> <rotate angle="21.25" x="-0.2745" y="1" z="-0.2932" /> <scale x="0.07561" y="0.05211" z="0.07696" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="212.8" x="0" y="1" z="0" /> <translate x="16.5" y="-0.8619" z="0" /> <rotate angle="120.4" x="-0.2514" y="1" z="-0.02508" /> <scale x="0.06147" y="0.04092" z="0.04462" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.4" x="0" y="1" z="0" /> <translate x="16.48" y="0.03555" z="0" /> <rotate angle="12.4" x="0.6555" y="1" z="0.7687" /> <scale x="0.1046" y="0.101" z="0.1178" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="230.4" x="0" y="1" z="0" /> <translate x="15.91" y="0.8238" z="0" /> <rotate angle="168.1" x="0.2036" y="1" z="-0.5587" /> <scale x="0.06771" y="0.0745" z="0.0759" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="23.43" x="0" y="1" z="0" /> <translate x="15.89" y="-0.5306" z="0" /> <rotate angle="350.3" x="-0.3284" y="1" z="-0.1019" /> <scale x="0.1027" y="0.09378" z="0.1315" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="208" x="0" y="1" z="0" /> <translate x="15.34" y="0.556" z="0" /> <rotate angle="36.88" x="-0.4841" y="1" z="0.3132" /> <scale x="0.1181" y="0.1015" z="0.1284" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="333.4" x="0" y="1" z="0" /> <translate x="15.03" y="-0.2207" z="0" /> <rotate angle="61.84" x="-0.3784" y="1" z="-0.8855" /> <scale x="0.07058" y="0.05361" z="0.06023" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.3" x="0" y="1" z="0" /> <translate x="15.03" y="0.3669" z="0" /> <rotate angle="301.7" x="0.6918" y="1" z="-0.5313" /> <scale x="0.07564" y="0.07379" z="0.07665" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="186.1" x="0" y="1" z="0" /> <translate x="15.63" y="-0.3455" z="0" /> <rotate angle="339.1" x="0.2399" y="1" z="0.4673" /> <scale x="0.1081" y="0.07908" z="0.1072" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.2" x="0" y="1" z="0" /> <translate x="16.31" y="-0.3852" z="0" /> <rotate angle="297.1" x="-0.6768" y="1" z="-0.5928" /> <scale x="0.116" y="0.09626" z="0.1068" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="328.5" x="0" y="1" z="0" /> <translate x="15.03" y="0.1846" z="0" /> <rotate angle="325.9" x="-0.795" y="1" z="0.6511" /> <scale x="0.06879" y="0.06653" z="0.07172" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="344.1" x="0" y="1" z="0" /> <translate x="15.71" y="0.1661" z="0" /> <rotate angle="26.65" x="-0.639" y="1" z="0.7705" /> <scale x="0.06101" y="0.03923" z="0.05338" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="183.3" x="0" y="1" z="0" /> <translate x="16.63" y="-0.4556" z="0" /> <rotate angle="350.9" x="-0.9286" y="1" z="-0.6038" /> <scale x="0.07199" y="0.06473" z="0.07459" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="79.04" x="0" y="1" z="0" /> <translate x="15.92" y="-0.136" z="0" /> <rotate angle="179.7" x="-0.5077" y="1" z="-0.914" /> <scale x="0.1167" y="0.07768" z="0.08571" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="109.4" x="0" y="1" z="0" /> <translate x="15.66" y="0.1146" z="0" /> <rotate angle="112.9" x="-0.647" y="1" z="0.5762" /> <scale x="0.1039" y="0.1043" z="0.08471" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="59.85" x="0" y="1" z="0" /> <translate x="16.03" y="-0.5694" z="0" /> <rotate angle="58.98" x="0.08888" y="1" z="0.02796" /> <scale x="0.07622" y="0.08551" z="0.08646" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="34.38" x="0" y="1" z="0" /> <translate x="14.98" y="-0.01855" z="0" /> <rotate angle="93.23" x="0.4531" y="1" z="0.5898" /> <scale x="0.09571" y="0.06301" z="0.09198" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="192.2" x="0" y="1" z="0" /> <translate x="16.74" y="-0.2861" z="0" /> <rotate angle="154.8" x="-0.1107" y="1" z="0.2139" /> <scale x="0.03783" y="0.037" z="0.04752" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="19.65" x="0" y="1" z="0" /> <translate x="15.94" y="0.1856" z="0" /> <rotate angle="219.8" x="-0.2437" y="1" z="-0.1668" /> <scale x="0.09017" y="0.07335" z="0.116" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="336.7" x="0" y="1" z="0" /> <translate x="16.89" y="0.2135" z="0" /> <rotate angle="200.3" x="-0.8258" y="1" z="0.5912" /> <scale x="0.05907" y="0.06624" z="0.0736" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="351.5" x="0" y="1" z="0" /> <translate x="15.36" y="-0.0254" z="0" /> <rotate angle="61.03" x="0.7416" y="1" z="0.3496" /> <scale x="0.0468" y="0.06204" z="0.0557" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="159.8" x="0" y="1" z="0" /> <translate x="15.38" y="0.3085" z="0" /> <rotate angle="149.7" x="-0.4836" y="1" z="-0.5462" /> <scale x="0.1154" y="0.08037" z="0.1367" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.75" x="0" y="1" z="0" /> <translate x="15.8" y="-0.08724" z="0" /> <rotate angle="289.4" x="0.6439" y="1" z="-0.3752" /> <scale x="0.1408" y="0.09144" z="0.1091" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="90.09" x="0" y="1" z="0" /> <translate x="15.42" y="0.152" z="0" /> <rotate angle="8.976" x="0.3247" y="1" z="-0.5167" /> <scale x="0.1114" y="0.09262" z="0.1032" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="307.7" x="0" y="1" z="0" /> <translate x="16.07" y="-0.3688" z="0" /> <rotate angle="330.4" x="0.6506" y="1" z="-0.492" /> <scale x="0.1133" y="0.09584" z="0.1213" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="268.4" x="0" y="1" z="0" /> <translate x="15.6" y="0.008139" z="0" /> <rotate angle="35.42" x="0.7357" y="1" z="0.8198" /> <scale x="0.06931" y="0.06169" z="0.07121" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126" x="0" y="1" z="0" /> <translate x="15.81" y="-0.4467" z="0" /> <rotate angle="10.96" x="-0.7723" y="1" z="0.4453" /> <scale x="0.1024" y="0.05811" z="0.1176" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118.4" x="0" y="1" z="0" /> <translate x="16.18" y="-0.3734" z="0" /> <rotate angle="212" x="0.7696" y="1" z="-0.7882" /> <scale x="0.1029" y="0.06599" z="0.1004" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="106.6" x="0" y="1" z="0" /> <translate x="14.95" y="-0.145" z="0" /> <rotate angle="55.91" x="-0.5994" y="1" z="0.7816" /> <scale x="0.04371" y="0.03333" z="0.0345" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202" x="0" y="1" z="0" /> <translate x="15.73" y="-0.339" z="0" /> <rotate angle="260.8" x="0.7997" y="1" z="-0.7997" /> <scale x="0.06271" y="0.08374" z="0.08858" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="21.65" x="0" y="1" z="0" /> <translate x="15.35" y="-0.1558" z="0" /> <rotate angle="213.3" x="0.4422" y="1" z="-0.002678" /> <scale x="0.04522" y="0.04191" z="0.06631" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="333" x="0" y="1" z="0" /> <translate x="16.66" y="0.3596" z="0" /> <rotate angle="32.17" x="-0.4564" y="1" z="-0.8184" /> <scale x="0.1497" y="0.1031" z="0.1178" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="25.14" x="0" y="1" z="0" /> <translate x="16.46" y="0.3813" z="0" /> <rotate angle="329.1" x="-0.5377" y="1" z="-0.6032" /> <scale x="0.07855" y="0.07549" z="0.07608" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="79.41" x="0" y="1" z="0" /> <translate x="16.81" y="0.1755" z="0" /> <rotate angle="81.71" x="0.1916" y="1" z="-0.5518" /> <scale x="0.08903" y="0.1087" z="0.1206" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="189.4" x="0" y="1" z="0" /> <translate x="16.39" y="-0.1562" z="0" /> <rotate angle="75.64" x="-0.9781" y="1" z="-0.2951" /> <scale x="0.09672" y="0.07464" z="0.06307" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="26.99" x="0" y="1" z="0" /> <translate x="15.5" y="0.2903" z="0" /> <rotate angle="193.1" x="-0.8304" y="1" z="-0.8772" /> <scale x="0.07935" y="0.05805" z="0.0577" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="294.9" x="0" y="1" z="0" /> <translate x="15.07" y="0.2763" z="0" /> <rotate angle="79.3" x="0.8669" y="1" z="-0.5195" /> <scale x="0.06157" y="0.05002" z="0.06069" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="234.1" x="0" y="1" z="0" /> <translate x="15.38" y="0.6731" z="0" /> <rotate angle="188.2" x="-0.8421" y="1" z="-0.8484" /> <scale x="0.1088" y="0.07646" z="0.1063" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="302.5" x="0" y="1" z="0" /> <translate x="16.82" y="-0.3115" z="0" /> <rotate angle="273.3" x="0.5573" y="1" z="0.3371" /> <scale x="0.09573" y="0.07475" z="0.06902" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.3" x="0" y="1" z="0" /> <translate x="15" y="-0.1367" z="0" /> <rotate angle="49.48" x="-0.4409" y="1" z="0.3329" /> <scale x="0.07935" y="0.06614" z="0.07731" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.1" x="0" y="1" z="0" /> <translate x="16.69" y="0.2408" z="0" /> <rotate angle="320" x="0.6335" y="1" z="-0.5776" /> <scale x="0.1155" y="0.08508" z="0.1293" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="76.71" x="0" y="1" z="0" /> <translate x="15" y="0.2649" z="0" /> <rotate angle="6.001" x="-0.187" y="1" z="-0.9456" /> <scale x="0.08741" y="0.05399" z="0.0854" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="295.3" x="0" y="1" z="0" /> <translate x="15.47" y="-0.1002" z="0" /> <rotate angle="285.8" x="0.3685" y="1" z="-0.1595" /> <scale x="0.1306" y="0.07297" z="0.09963" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="47.68" x="0" y="1" z="0" /> <translate x="15.24" y="-0.2365" z="0" /> <rotate angle="190.2" x="0.2254" y="1" z="-0.8965" /> <scale x="0.1207" y="0.0866" z="0.1021" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.68" x="0" y="1" z="0" /> <translate x="15.99" y="0.3317" z="0" /> <rotate angle="90.66" x="0.3079" y="1" z="0.6048" /> <scale x="0.09601" y="0.05455" z="0.07153" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36" x="0" y="1" z="0" /> <translate x="15.67" y="-0.2426" z="0" /> <rotate angle="319.3" x="-0.6082" y="1" z="0.6777" /> <scale x="0.08727" y="0.09705" z="0.106" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="329.7" x="0" y="1" z="0" /> <translate x="16.12" y="-0.5195" z="0" /> <rotate angle="62.04" x="-0.1718" y="1" z="-0.2618" /> <scale x="0.05019" y="0.0413" z="0.06792" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.3" x="0" y="1" z="0" /> <translate x="16.36" y="0.2504" z="0" /> <rotate angle="261.2" x="-0.6755" y="1" z="0.9848" /> <scale x="0.04718" y="0.04071" z="0.05552" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="5.783" x="0" y="1" z="0" /> <translate x="15.29" y="0.04853" z="0" /> <rotate angle="162.6" x="-0.3737" y="1" z="-0.3728" /> <scale x="0.1052" y="0.07314" z="0.1072" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="154.4" x="0" y="1" z="0" /> <translate x="15.12" y="-0.04755" z="0" /> <rotate angle="66.77" x="0.6104" y="1" z="-0.9745" /> <scale x="0.1158" y="0.08529" z="0.1097" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="81.35" x="0" y="1" z="0" /> <translate x="15.45" y="-0.2073" z="0" /> <rotate angle="103.3" x="0.4483" y="1" z="-0.9789" /> <scale x="0.1303" y="0.06923" z="0.101" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="326.3" x="0" y="1" z="0" /> <translate x="15.5" y="0.2856" z="0" /> <rotate angle="154.7" x="0.5851" y="1" z="-0.01141" /> <scale x="0.1238" y="0.1005" z="0.1027" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.79" x="0" y="1" z="0" /> <translate x="16.13" y="0.5889" z="0" /> <rotate angle="24.77" x="0.1047" y="1" z="-0.1065" /> <scale x="0.09191" y="0.07533" z="0.09335" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="16.59" x="0" y="1" z="0" /> <translate x="15.48" y="0.5472" z="0" /> <rotate angle="247" x="0.3271" y="1" z="0.2674" /> <scale x="0.04776" y="0.05603" z="0.05099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="27.72" x="0" y="1" z="0" /> <translate x="15.33" y="0.02409" z="0" /> <rotate angle="12.53" x="0.4217" y="1" z="0.546" /> <scale x="0.1065" y="0.08223" z="0.1138" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="348" x="0" y="1" z="0" /> <translate x="15.53" y="-0.3031" z="0" /> <rotate angle="203.2" x="0.151" y="1" z="-0.6271" /> <scale x="0.1147" y="0.1153" z="0.1204" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="141" x="0" y="1" z="0" /> <translate x="15.91" y="-0.7677" z="0" /> <rotate angle="28.28" x="-0.6463" y="1" z="-0.3027" /> <scale x="0.1149" y="0.08182" z="0.1421" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="352.6" x="0" y="1" z="0" /> <translate x="15.83" y="-0.5287" z="0" /> <rotate angle="338.3" x="0.2072" y="1" z="-0.5129" /> <scale x="0.07178" y="0.03834" z="0.06425" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="76.68" x="0" y="1" z="0" /> <translate x="16.51" y="0.3807" z="0" /> <rotate angle="262.5" x="0.4771" y="1" z="0.3406" /> <scale x="0.08041" y="0.04933" z="0.04858" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="3.667" x="0" y="1" z="0" /> <translate x="15.64" y="-0.7751" z="0" /> <rotate angle="162.8" x="-0.3627" y="1" z="-0.0324" /> <scale x="0.0465" y="0.03591" z="0.05216" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.7" x="0" y="1" z="0" /> <translate x="14.98" y="0.04656" z="0" /> <rotate angle="99.28" x="-0.2663" y="1" z="0.3686" /> <scale x="0.05858" y="0.04891" z="0.0629" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="84.12" x="0" y="1" z="0" /> <translate x="16.81" y="0.2579" z="0" /> <rotate angle="257.3" x="-0.2475" y="1" z="0.6108" /> <scale x="0.1151" y="0.0761" z="0.09169" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="326.8" x="0" y="1" z="0" /> <translate x="15.2" y="0.1378" z="0" /> <rotate angle="228.6" x="0.7522" y="1" z="-0.3206" /> <scale x="0.08452" y="0.08315" z="0.1245" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="102.5" x="0" y="1" z="0" /> <translate x="15.98" y="-0.2716" z="0" /> <rotate angle="82.81" x="-0.8195" y="1" z="0.3793" /> <scale x="0.05178" y="0.05295" z="0.04818" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="56.79" x="0" y="1" z="0" /> <translate x="15.45" y="0.3287" z="0" /> <rotate angle="186" x="0.5535" y="1" z="-0.279" /> <scale x="0.1186" y="0.09214" z="0.105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.62" x="0" y="1" z="0" /> <translate x="15.27" y="-0.1213" z="0" /> <rotate angle="101.5" x="0.4347" y="1" z="-0.3595" /> <scale x="0.103" y="0.1096" z="0.1155" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="79.62" x="0" y="1" z="0" /> <translate x="15.8" y="-0.3804" z="0" /> <rotate angle="130.6" x="-0.7456" y="1" z="-0.7052" /> <scale x="0.05876" y="0.07782" z="0.07353" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="66.09" x="0" y="1" z="0" /> <translate x="15.04" y="-0.4815" z="0" /> <rotate angle="20.84" x="-0.6053" y="1" z="-0.5966" /> <scale x="0.09986" y="0.1074" z="0.1338" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="313.5" x="0" y="1" z="0" /> <translate x="16.39" y="-0.1513" z="0" /> <rotate angle="154.5" x="0.8873" y="1" z="0.6747" /> <scale x="0.03862" y="0.03037" z="0.04918" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="102.8" x="0" y="1" z="0" /> <translate x="15.44" y="-0.3571" z="0" /> <rotate angle="141.7" x="0.9346" y="1" z="-0.303" /> <scale x="0.09094" y="0.1056" z="0.1175" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="277.6" x="0" y="1" z="0" /> <translate x="16.83" y="-0.003521" z="0" /> <rotate angle="300.3" x="-0.4043" y="1" z="-0.09392" /> <scale x="0.1552" y="0.09349" z="0.1401" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="331.3" x="0" y="1" z="0" /> <translate x="16.46" y="-0.2056" z="0" /> <rotate angle="3.776" x="0.1488" y="1" z="0.2283" /> <scale x="0.04723" y="0.04184" z="0.0446" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="238.3" x="0" y="1" z="0" /> <translate x="15.23" y="0.5675" z="0" /> <rotate angle="73.44" x="-0.002326" y="1" z="-0.248" /> <scale x="0.03369" y="0.03789" z="0.03348" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.6" x="0" y="1" z="0" /> <translate x="15.17" y="-0.3647" z="0" /> <rotate angle="90.41" x="-0.9512" y="1" z="0.3943" /> <scale x="0.07174" y="0.05605" z="0.07366" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="324.4" x="0" y="1" z="0" /> <translate x="15.6" y="-0.03747" z="0" /> <rotate angle="255.9" x="0.04237" y="1" z="0.6396" /> <scale x="0.079" y="0.05481" z="0.07042" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="200.4" x="0" y="1" z="0" /> <translate x="16.38" y="0.4003" z="0" /> <rotate angle="335.6" x="-0.8476" y="1" z="-0.4356" /> <scale x="0.1204" y="0.1064" z="0.1236" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="59.94" x="0" y="1" z="0" /> <translate x="16.64" y="0.02721" z="0" /> <rotate angle="218" x="0.4189" y="1" z="-0.4889" /> <scale x="0.1041" y="0.09127" z="0.1083" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.8" x="0" y="1" z="0" /> <translate x="15.8" y="-0.3335" z="0" /> <rotate angle="104" x="-0.2984" y="1" z="0.9576" /> <scale x="0.05834" y="0.04989" z="0.1038" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="111.6" x="0" y="1" z="0" /> <translate x="15.08" y="0.005878" z="0" /> <rotate angle="45.62" x="-0.562" y="1" z="0.5336" /> <scale x="0.1111" y="0.1016" z="0.104" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.3" x="0" y="1" z="0" /> <translate x="16.23" y="-0.05738" z="0" /> <rotate angle="302.8" x="-0.5524" y="1" z="0.5574" /> <scale x="0.0826" y="0.06818" z="0.0974" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.7" x="0" y="1" z="0" /> <translate x="16.37" y="-0.4525" z="0" /> <rotate angle="8.252" x="0.1674" y="1" z="0.3936" /> <scale x="0.03867" y="0.04594" z="0.04137" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="296.4" x="0" y="1" z="0" /> <translate x="16.33" y="-0.2714" z="0" /> <rotate angle="207.3" x="0.3736" y="1" z="0.0321" /> <scale x="0.1062" y="0.09638" z="0.09463" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.9" x="0" y="1" z="0" /> <translate x="14.99" y="-0.1892" z="0" /> <rotate angle="310.4" x="0.3214" y="1" z="0.5226" /> <scale x="0.07046" y="0.08774" z="0.104" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.3" x="0" y="1" z="0" /> <translate x="16.78" y="-0.3782" z="0" /> <rotate angle="220.6" x="0.5712" y="1" z="0.9781" /> <scale x="0.08992" y="0.06359" z="0.07696" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="71.06" x="0" y="1" z="0" /> <translate x="16.82" y="-0.2271" z="0" /> <rotate angle="123.1" x="-0.3845" y="1" z="0.061" /> <scale x="0.06297" y="0.05857" z="0.07782" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172.8" x="0" y="1" z="0" /> <translate x="15.7" y="-0.01661" z="0" /> <rotate angle="39.56" x="-0.6431" y="1" z="-0.2515" /> <scale x="0.1127" y="0.1196" z="0.1333" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="70.84" x="0" y="1" z="0" /> <translate x="15.11" y="0.05086" z="0" /> <rotate angle="244.9" x="0.6727" y="1" z="-0.1295" /> <scale x="0.1084" y="0.07199" z="0.1099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="76.26" x="0" y="1" z="0" /> <translate x="14.97" y="-0.3621" z="0" /> <rotate angle="250.1" x="-0.5308" y="1" z="-0.4491" /> <scale x="0.1099" y="0.08049" z="0.1318" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="67.86" x="0" y="1" z="0" /> <translate x="16.59" y="-0.2293" z="0" /> <rotate angle="8.287" x="0.6625" y="1" z="0.5367" /> <scale x="0.07932" y="0.06822" z="0.07823" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="113.5" x="0" y="1" z="0" /> <translate x="15.59" y="0.2484" z="0" /> <rotate angle="114.2" x="0.9586" y="1" z="-0.7112" /> <scale x="0.1289" y="0.07446" z="0.1208" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="62.92" x="0" y="1" z="0" /> <translate x="16.29" y="-0.1158" z="0" /> <rotate angle="81.18" x="0.2333" y="1" z="-0.5304" /> <scale x="0.06919" y="0.06698" z="0.05653" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.8" x="0" y="1" z="0" /> <translate x="15.34" y="-0.3369" z="0" /> <rotate angle="283.2" x="-0.3834" y="1" z="0.7986" /> <scale x="0.05204" y="0.04326" z="0.03906" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="344" x="0" y="1" z="0" /> <translate x="16.31" y="-0.3832" z="0" /> <rotate angle="335.5" x="0.4159" y="1" z="0.8358" /> <scale x="0.0698" y="0.05184" z="0.09456" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="120.4" x="0" y="1" z="0" /> <translate x="15.06" y="-1.293" z="0" /> <rotate angle="175.5" x="-0.5171" y="1" z="-0.2191" /> <scale x="0.1125" y="0.08043" z="0.08859" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="345.5" x="0" y="1" z="0" /> <translate x="16.74" y="0.1689" z="0" /> <rotate angle="324.7" x="-0.8477" y="1" z="0.9508" /> <scale x="0.1069" y="0.06941" z="0.1034" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="62.25" x="0" y="1" z="0" /> <translate x="14.99" y="0.3528" z="0" /> <rotate angle="50.07" x="0.5611" y="1" z="-0.5754" /> <scale x="0.08998" y="0.1041" z="0.1235" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="256.3" x="0" y="1" z="0" /> <translate x="15" y="0.05107" z="0" /> <rotate angle="179.9" x="-0.2272" y="1" z="-0.7074" /> <scale x="0.1018" y="0.09802" z="0.08307" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="152.1" x="0" y="1" z="0" /> <translate x="16.84" y="0.8707" z="0" /> <rotate angle="222.2" x="0.94" y="1" z="-0.1109" /> <scale x="0.08363" y="0.06545" z="0.07421" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.9" x="0" y="1" z="0" /> <translate x="15.87" y="0.1989" z="0" /> <rotate angle="267.7" x="-0.6489" y="1" z="0.7771" /> <scale x="0.08976" y="0.04538" z="0.08794" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="14.29" x="0" y="1" z="0" /> <translate x="16.34" y="0.5773" z="0" /> <rotate angle="334.2" x="-0.264" y="1" z="-0.652" /> <scale x="0.1372" y="0.1094" z="0.1526" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="136.5" x="0" y="1" z="0" /> <translate x="15.11" y="-0.1399" z="0" /> <rotate angle="164.5" x="0.2072" y="1" z="-0.2597" /> <scale x="0.1163" y="0.1203" z="0.09295" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="255.5" x="0" y="1" z="0" /> <translate x="15.43" y="0.7195" z="0" /> <rotate angle="109.2" x="-0.01366" y="1" z="0.7145" /> <scale x="0.07915" y="0.08082" z="0.06734" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="210.9" x="0" y="1" z="0" /> <translate x="15.82" y="0.1364" z="0" /> <rotate angle="193.9" x="-0.7308" y="1" z="-0.5112" /> <scale x="0.1214" y="0.07226" z="0.07826" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="237.2" x="0" y="1" z="0" /> <translate x="15.8" y="0.008712" z="0" /> <rotate angle="172.2" x="0.9372" y="1" z="0.9813" /> <scale x="0.1537" y="0.1089" z="0.132" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="341" x="0" y="1" z="0" /> <translate x="16.19" y="0.01778" z="0" /> <rotate angle="204.6" x="-0.3509" y="1" z="0.1801" /> <scale x="0.1245" y="0.06867" z="0.09881" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209.9" x="0" y="1" z="0" /> <translate x="16.75" y="-0.3481" z="0" /> <rotate angle="316.3" x="0.7346" y="1" z="0.5138" /> <scale x="0.06277" y="0.05472" z="0.06415" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="93.59" x="0" y="1" z="0" /> <translate x="16.13" y="0.08407" z="0" /> <rotate angle="43.71" x="0.8539" y="1" z="0.1778" /> <scale x="0.05478" y="0.04338" z="0.05923" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="359.5" x="0" y="1" z="0" /> <translate x="15.08" y="-0.09497" z="0" /> <rotate angle="251.8" x="-0.7772" y="1" z="0.2125" /> <scale x="0.1089" y="0.09454" z="0.1599" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.3" x="0" y="1" z="0" /> <translate x="16.5" y="-0.639" z="0" /> <rotate angle="91.23" x="0.5985" y="1" z="0.8937" /> <scale x="0.05608" y="0.03762" z="0.03934" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347.6" x="0" y="1" z="0" /> <translate x="14.98" y="0.3638" z="0" /> <rotate angle="77.75" x="0.06958" y="1" z="-0.8397" /> <scale x="0.05431" y="0.06659" z="0.0767" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="339.7" x="0" y="1" z="0" /> <translate x="16.59" y="-0.3305" z="0" /> <rotate angle="343.8" x="0.8066" y="1" z="0.2812" /> <scale x="0.1374" y="0.07115" z="0.105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="39.9" x="0" y="1" z="0" /> <translate x="15.89" y="-0.411" z="0" /> <rotate angle="346.5" x="-0.6626" y="1" z="-0.5869" /> <scale x="0.05484" y="0.04745" z="0.05582" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353.6" x="0" y="1" z="0" /> <translate x="15.16" y="-0.1417" z="0" /> <rotate angle="312.5" x="0.8324" y="1" z="-0.9711" /> <scale x="0.0402" y="0.03536" z="0.04705" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="288.5" x="0" y="1" z="0" /> <translate x="15.34" y="-0.5037" z="0" /> <rotate angle="230.3" x="0.5333" y="1" z="-0.2711" /> <scale x="0.05222" y="0.04952" z="0.04815" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="38.98" x="0" y="1" z="0" /> <translate x="16.29" y="-0.4148" z="0" /> <rotate angle="51.24" x="0.07239" y="1" z="-0.1202" /> <scale x="0.05278" y="0.0333" z="0.04336" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="235" x="0" y="1" z="0" /> <translate x="15.08" y="-0.1009" z="0" /> <rotate angle="142.3" x="0.2736" y="1" z="0.9689" /> <scale x="0.1202" y="0.06691" z="0.1385" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="301.2" x="0" y="1" z="0" /> <translate x="15.62" y="0.4252" z="0" /> <rotate angle="219.7" x="0.6849" y="1" z="-0.6429" /> <scale x="0.06332" y="0.05042" z="0.04918" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="222.1" x="0" y="1" z="0" /> <translate x="15.98" y="0.1612" z="0" /> <rotate angle="98" x="0.393" y="1" z="0.3285" /> <scale x="0.06118" y="0.03296" z="0.06464" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="242.6" x="0" y="1" z="0" /> <translate x="16.44" y="0.6708" z="0" /> <rotate angle="147.2" x="-0.2912" y="1" z="0.2505" /> <scale x="0.06211" y="0.0539" z="0.0726" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="33.26" x="0" y="1" z="0" /> <translate x="15.98" y="-0.4312" z="0" /> <rotate angle="25.53" x="-0.9126" y="1" z="0.8997" /> <scale x="0.05098" y="0.06105" z="0.06198" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="181.1" x="0" y="1" z="0" /> <translate x="15.18" y="0.3102" z="0" /> <rotate angle="195.3" x="0.01566" y="1" z="0.1605" /> <scale x="0.04735" y="0.0354" z="0.03329" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="39.16" x="0" y="1" z="0" /> <translate x="14.91" y="-0.0161" z="0" /> <rotate angle="52.96" x="-0.7094" y="1" z="0.6409" /> <scale x="0.08013" y="0.08122" z="0.08732" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="82.95" x="0" y="1" z="0" /> <translate x="16.09" y="-0.01583" z="0" /> <rotate angle="129.8" x="-0.3293" y="1" z="-0.282" /> <scale x="0.06322" y="0.05346" z="0.07672" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="305.8" x="0" y="1" z="0" /> <translate x="16.85" y="0.04174" z="0" /> <rotate angle="86.72" x="-0.9959" y="1" z="0.02404" /> <scale x="0.08444" y="0.06452" z="0.09598" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="254.5" x="0" y="1" z="0" /> <translate x="15.53" y="-0.5907" z="0" /> <rotate angle="354.6" x="-0.2276" y="1" z="0.4604" /> <scale x="0.1044" y="0.1093" z="0.1545" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.52" x="0" y="1" z="0" /> <translate x="15.9" y="0.3995" z="0" /> <rotate angle="307.4" x="0.8354" y="1" z="0.1751" /> <scale x="0.0647" y="0.08723" z="0.08775" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="157.9" x="0" y="1" z="0" /> <translate x="16.26" y="0.4553" z="0" /> <rotate angle="329.9" x="0.4295" y="1" z="0.06508" /> <scale x="0.06862" y="0.05095" z="0.09827" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="301.9" x="0" y="1" z="0" /> <translate x="15.56" y="-0.1168" z="0" /> <rotate angle="140" x="-0.1497" y="1" z="-0.8614" /> <scale x="0.1238" y="0.09704" z="0.1278" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.6" x="0" y="1" z="0" /> <translate x="16.51" y="0.6027" z="0" /> <rotate angle="62.56" x="-0.1086" y="1" z="0.2052" /> <scale x="0.08044" y="0.06404" z="0.0798" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="317.6" x="0" y="1" z="0" /> <translate x="14.94" y="0.1827" z="0" /> <rotate angle="249.6" x="-0.1468" y="1" z="-0.4541" /> <scale x="0.08839" y="0.09062" z="0.09811" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="191.3" x="0" y="1" z="0" /> <translate x="16.68" y="0.1378" z="0" /> <rotate angle="255.2" x="0.2352" y="1" z="0.5402" /> <scale x="0.1201" y="0.1043" z="0.1476" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="40.85" x="0" y="1" z="0" /> <translate x="16.04" y="-0.03023" z="0" /> <rotate angle="352.7" x="0.9502" y="1" z="0.2441" /> <scale x="0.04156" y="0.03847" z="0.05667" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="291.5" x="0" y="1" z="0" /> <translate x="15.68" y="0.4106" z="0" /> <rotate angle="40.66" x="-0.5663" y="1" z="0.3729" /> <scale x="0.04501" y="0.0443" z="0.0528" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="338.6" x="0" y="1" z="0" /> <translate x="15.79" y="-0.7394" z="0" /> <rotate angle="117.2" x="-0.8932" y="1" z="0.6206" /> <scale x="0.1177" y="0.08712" z="0.1269" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.5" x="0" y="1" z="0" /> <translate x="15.1" y="-0.0857" z="0" /> <rotate angle="53.39" x="0.6141" y="1" z="0.4139" /> <scale x="0.1219" y="0.09759" z="0.09314" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.3" x="0" y="1" z="0" /> <translate x="15.96" y="-0.3815" z="0" /> <rotate angle="248.3" x="0.5646" y="1" z="-0.7272" /> <scale x="0.09636" y="0.0904" z="0.149" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="147.2" x="0" y="1" z="0" /> <translate x="15.84" y="0.4847" z="0" /> <rotate angle="276.1" x="-0.817" y="1" z="0.8742" /> <scale x="0.04376" y="0.02801" z="0.04205" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="269.1" x="0" y="1" z="0" /> <translate x="15.63" y="0.4424" z="0" /> <rotate angle="121.9" x="-0.7044" y="1" z="-0.1808" /> <scale x="0.1023" y="0.0621" z="0.08418" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="79.08" x="0" y="1" z="0" /> <translate x="15.91" y="0.2985" z="0" /> <rotate angle="102.4" x="-0.8927" y="1" z="0.5023" /> <scale x="0.07086" y="0.05887" z="0.06907" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="144.1" x="0" y="1" z="0" /> <translate x="16.85" y="0.3514" z="0" /> <rotate angle="5.737" x="0.9249" y="1" z="-0.1988" /> <scale x="0.1038" y="0.08874" z="0.1003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="297.5" x="0" y="1" z="0" /> <translate x="14.91" y="0.3326" z="0" /> <rotate angle="84.02" x="-0.07816" y="1" z="-0.1785" /> <scale x="0.1203" y="0.1129" z="0.1069" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="119.4" x="0" y="1" z="0" /> <translate x="15.25" y="0.06882" z="0" /> <rotate angle="202" x="-0.8543" y="1" z="-0.3709" /> <scale x="0.0437" y="0.04958" z="0.05836" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="342.4" x="0" y="1" z="0" /> <translate x="16.69" y="0.01271" z="0" /> <rotate angle="231.3" x="0.0663" y="1" z="0.1745" /> <scale x="0.1107" y="0.1039" z="0.1027" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="19.2" x="0" y="1" z="0" /> <translate x="15.36" y="-0.08583" z="0" /> <rotate angle="129" x="-0.3079" y="1" z="0.1449" /> <scale x="0.06288" y="0.05428" z="0.07056" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="225.1" x="0" y="1" z="0" /> <translate x="16.38" y="0.4142" z="0" /> <rotate angle="256.5" x="0.8131" y="1" z="0.4624" /> <scale x="0.07466" y="0.07171" z="0.1047" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="215.4" x="0" y="1" z="0" /> <translate x="16.12" y="-0.05436" z="0" /> <rotate angle="348.3" x="-0.3878" y="1" z="0.02886" /> <scale x="0.06562" y="0.0502" z="0.09287" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="24.45" x="0" y="1" z="0" /> <translate x="16.56" y="0.4545" z="0" /> <rotate angle="248.4" x="0.1915" y="1" z="0.8129" /> <scale x="0.07763" y="0.04446" z="0.06461" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="264.3" x="0" y="1" z="0" /> <translate x="15.86" y="-0.2718" z="0" /> <rotate angle="251.5" x="-0.7822" y="1" z="0.5994" /> <scale x="0.09674" y="0.0495" z="0.07139" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="127" x="0" y="1" z="0" /> <translate x="16.67" y="0.223" z="0" /> <rotate angle="203.3" x="0.5505" y="1" z="0.8844" /> <scale x="0.07136" y="0.05786" z="0.05494" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="206.4" x="0" y="1" z="0" /> <translate x="16.69" y="0.7175" z="0" /> <rotate angle="36.84" x="0.1499" y="1" z="0.8401" /> <scale x="0.05693" y="0.04945" z="0.06236" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="194.6" x="0" y="1" z="0" /> <translate x="15.26" y="-0.5908" z="0" /> <rotate angle="102.6" x="0.1445" y="1" z="-0.6713" /> <scale x="0.08432" y="0.05198" z="0.05078" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.8" x="0" y="1" z="0" /> <translate x="15.87" y="-0.1449" z="0" /> <rotate angle="141.6" x="0.702" y="1" z="-0.6303" /> <scale x="0.05578" y="0.03832" z="0.05901" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="190.6" x="0" y="1" z="0" /> <translate x="15.46" y="-0.2421" z="0" /> <rotate angle="222.6" x="0.3596" y="1" z="-0.8486" /> <scale x="0.04095" y="0.04317" z="0.05302" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349.3" x="0" y="1" z="0" /> <translate x="16.77" y="-0.01319" z="0" /> <rotate angle="347.3" x="-0.7313" y="1" z="-0.01805" /> <scale x="0.08369" y="0.09548" z="0.09873" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.45" x="0" y="1" z="0" /> <translate x="15.16" y="0.2127" z="0" /> <rotate angle="53.98" x="-0.4085" y="1" z="-0.5028" /> <scale x="0.1225" y="0.06918" z="0.1354" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="91.5" x="0" y="1" z="0" /> <translate x="16.09" y="0.6321" z="0" /> <rotate angle="103.9" x="-0.7389" y="1" z="0.8652" /> <scale x="0.1445" y="0.09747" z="0.08841" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="217.9" x="0" y="1" z="0" /> <translate x="16.33" y="0.04678" z="0" /> <rotate angle="131.6" x="-0.05397" y="1" z="0.2216" /> <scale x="0.1254" y="0.1077" z="0.08833" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="180.2" x="0" y="1" z="0" /> <translate x="15.4" y="-0.2082" z="0" /> <rotate angle="314.5" x="-0.6302" y="1" z="0.03712" /> <scale x="0.05604" y="0.02975" z="0.04474" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="75.07" x="0" y="1" z="0" /> <translate x="15.13" y="0.4808" z="0" /> <rotate angle="116.9" x="0.3576" y="1" z="0.7375" /> <scale x="0.1178" y="0.07266" z="0.1188" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="63.96" x="0" y="1" z="0" /> <translate x="16.36" y="-0.06975" z="0" /> <rotate angle="304.6" x="-0.1854" y="1" z="0.1536" /> <scale x="0.06554" y="0.03787" z="0.04972" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="211.5" x="0" y="1" z="0" /> <translate x="16.48" y="0.3447" z="0" /> <rotate angle="4.035" x="0.6277" y="1" z="0.03634" /> <scale x="0.09892" y="0.05558" z="0.1042" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="315.4" x="0" y="1" z="0" /> <translate x="15.22" y="0.5071" z="0" /> <rotate angle="75.22" x="0.1546" y="1" z="0.1992" /> <scale x="0.06688" y="0.07247" z="0.08182" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.51" x="0" y="1" z="0" /> <translate x="15.95" y="0.3223" z="0" /> <rotate angle="201.6" x="-0.3666" y="1" z="-0.135" /> <scale x="0.07618" y="0.08997" z="0.08678" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="352.7" x="0" y="1" z="0" /> <translate x="15.66" y="-0.2635" z="0" /> <rotate angle="52.04" x="0.5416" y="1" z="0.7878" /> <scale x="0.06672" y="0.07541" z="0.09663" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241" x="0" y="1" z="0" /> <translate x="16.78" y="0.05559" z="0" /> <rotate angle="166.4" x="0.4484" y="1" z="0.8906" /> <scale x="0.08043" y="0.05882" z="0.07142" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="63.89" x="0" y="1" z="0" /> <translate x="14.95" y="-0.08368" z="0" /> <rotate angle="154.6" x="-0.8743" y="1" z="0.4054" /> <scale x="0.1464" y="0.1207" z="0.09421" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="41.52" x="0" y="1" z="0" /> <translate x="15.12" y="-0.09731" z="0" /> <rotate angle="252.2" x="0.3998" y="1" z="-0.1353" /> <scale x="0.04656" y="0.05543" z="0.07318" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="73.17" x="0" y="1" z="0" /> <translate x="15.28" y="0.1323" z="0" /> <rotate angle="179.6" x="-0.3906" y="1" z="-0.8427" /> <scale x="0.06748" y="0.04109" z="0.06786" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="145.2" x="0" y="1" z="0" /> <translate x="16.6" y="0.07495" z="0" /> <rotate angle="277.3" x="-0.8288" y="1" z="-0.07592" /> <scale x="0.1199" y="0.07676" z="0.08547" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="129.5" x="0" y="1" z="0" /> <translate x="15.28" y="0.2822" z="0" /> <rotate angle="346.6" x="-0.5489" y="1" z="-0.3926" /> <scale x="0.09154" y="0.08471" z="0.09912" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126.6" x="0" y="1" z="0" /> <translate x="15.19" y="0.09295" z="0" /> <rotate angle="279.8" x="0.4573" y="1" z="0.8438" /> <scale x="0.06527" y="0.04929" z="0.0571" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="195.8" x="0" y="1" z="0" /> <translate x="16.06" y="-0.6524" z="0" /> <rotate angle="282.3" x="-0.4188" y="1" z="0.1868" /> <scale x="0.08436" y="0.05588" z="0.08083" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.9" x="0" y="1" z="0" /> <translate x="15.23" y="-0.4539" z="0" /> <rotate angle="247.2" x="-0.05472" y="1" z="0.2207" /> <scale x="0.09474" y="0.05473" z="0.05796" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.9" x="0" y="1" z="0" /> <translate x="15.95" y="-0.4324" z="0" /> <rotate angle="19.1" x="-0.3003" y="1" z="-0.7616" /> <scale x="0.08534" y="0.08235" z="0.06358" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.16" x="0" y="1" z="0" /> <translate x="16.4" y="0.1453" z="0" /> <rotate angle="136.9" x="0.9823" y="1" z="-0.8432" /> <scale x="0.08104" y="0.07772" z="0.09527" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.9" x="0" y="1" z="0" /> <translate x="15.95" y="0.09542" z="0" /> <rotate angle="120.5" x="-0.727" y="1" z="-0.9669" /> <scale x="0.1147" y="0.09495" z="0.1157" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="239.8" x="0" y="1" z="0" /> <translate x="16.49" y="0.3029" z="0" /> <rotate angle="161.5" x="-0.7766" y="1" z="-0.4106" /> <scale x="0.1096" y="0.07881" z="0.07519" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="275.6" x="0" y="1" z="0" /> <translate x="16.07" y="0.5444" z="0" /> <rotate angle="227.8" x="0.1004" y="1" z="-0.7577" /> <scale x="0.1324" y="0.06938" z="0.1201" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="179.8" x="0" y="1" z="0" /> <translate x="16.71" y="-0.4314" z="0" /> <rotate angle="144.2" x="0.6903" y="1" z="0.4416" /> <scale x="0.1312" y="0.09506" z="0.07711" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.4" x="0" y="1" z="0" /> <translate x="15.81" y="-0.2622" z="0" /> <rotate angle="60.96" x="0.2619" y="1" z="0.1479" /> <scale x="0.07064" y="0.06013" z="0.05697" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.4" x="0" y="1" z="0" /> <translate x="15.94" y="0.2089" z="0" /> <rotate angle="107.6" x="0.2037" y="1" z="-0.3899" /> <scale x="0.09334" y="0.0517" z="0.07326" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="152.3" x="0" y="1" z="0" /> <translate x="15" y="-0.2063" z="0" /> <rotate angle="87.3" x="-0.07804" y="1" z="0.8139" /> <scale x="0.111" y="0.05921" z="0.08528" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="335" x="0" y="1" z="0" /> <translate x="16.35" y="0.3247" z="0" /> <rotate angle="260.4" x="-0.469" y="1" z="0.1083" /> <scale x="0.1242" y="0.1052" z="0.09693" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.53" x="0" y="1" z="0" /> <translate x="15.92" y="-0.5702" z="0" /> <rotate angle="190.1" x="-0.3785" y="1" z="-0.1724" /> <scale x="0.101" y="0.0612" z="0.08729" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="7.434" x="0" y="1" z="0" /> <translate x="15.2" y="0.4378" z="0" /> <rotate angle="32.73" x="-0.5643" y="1" z="0.8558" /> <scale x="0.07736" y="0.05812" z="0.07873" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.17" x="0" y="1" z="0" /> <translate x="15.25" y="-0.3653" z="0" /> <rotate angle="159.8" x="0.9741" y="1" z="-0.7776" /> <scale x="0.1439" y="0.0988" z="0.115" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="173.8" x="0" y="1" z="0" /> <translate x="16.43" y="-0.1338" z="0" /> <rotate angle="268.6" x="-0.6551" y="1" z="0.7943" /> <scale x="0.07601" y="0.09282" z="0.1261" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="51.8" x="0" y="1" z="0" /> <translate x="14.93" y="-0.1615" z="0" /> <rotate angle="232.7" x="0.5214" y="1" z="-0.3074" /> <scale x="0.1122" y="0.06922" z="0.07965" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="275.1" x="0" y="1" z="0" /> <translate x="15.66" y="-0.5116" z="0" /> <rotate angle="49.89" x="0.3786" y="1" z="0.5612" /> <scale x="0.09019" y="0.07101" z="0.0883" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="270.6" x="0" y="1" z="0" /> <translate x="16.16" y="-0.218" z="0" /> <rotate angle="270.8" x="-0.05471" y="1" z="-0.421" /> <scale x="0.1663" y="0.0912" z="0.1418" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126.8" x="0" y="1" z="0" /> <translate x="15.21" y="-0.1447" z="0" /> <rotate angle="353.5" x="0.2979" y="1" z="0.0992" /> <scale x="0.1135" y="0.1122" z="0.09292" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="38.46" x="0" y="1" z="0" /> <translate x="15.03" y="-0.1785" z="0" /> <rotate angle="17.65" x="0.7215" y="1" z="0.3636" /> <scale x="0.08158" y="0.09394" z="0.1056" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="77.79" x="0" y="1" z="0" /> <translate x="15.65" y="0.003024" z="0" /> <rotate angle="338.6" x="0.9053" y="1" z="0.2381" /> <scale x="0.1245" y="0.07654" z="0.1194" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="295.5" x="0" y="1" z="0" /> <translate x="15.05" y="-0.1576" z="0" /> <rotate angle="118.9" x="0.1097" y="1" z="0.2447" /> <scale x="0.08618" y="0.05272" z="0.08552" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.2" x="0" y="1" z="0" /> <translate x="15.07" y="-0.6666" z="0" /> <rotate angle="339" x="-0.7468" y="1" z="0.417" /> <scale x="0.06848" y="0.0611" z="0.09117" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="42" x="0" y="1" z="0" /> <translate x="15.03" y="0.6012" z="0" /> <rotate angle="37.71" x="-0.04713" y="1" z="0.8171" /> <scale x="0.105" y="0.08626" z="0.1116" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.58" x="0" y="1" z="0" /> <translate x="16.32" y="0.4374" z="0" /> <rotate angle="22.88" x="-0.146" y="1" z="0.9455" /> <scale x="0.04752" y="0.03123" z="0.03468" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="52.34" x="0" y="1" z="0" /> <translate x="15.78" y="-0.1155" z="0" /> <rotate angle="299.1" x="0.589" y="1" z="-0.08079" /> <scale x="0.05603" y="0.05926" z="0.04683" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="248.9" x="0" y="1" z="0" /> <translate x="16" y="0.313" z="0" /> <rotate angle="235.3" x="0.9422" y="1" z="-0.8929" /> <scale x="0.0945" y="0.1167" z="0.154" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="220.5" x="0" y="1" z="0" /> <translate x="16.39" y="0.3891" z="0" /> <rotate angle="329.3" x="-0.5424" y="1" z="-0.5008" /> <scale x="0.1253" y="0.08547" z="0.1352" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="295.7" x="0" y="1" z="0" /> <translate x="16.41" y="0.1907" z="0" /> <rotate angle="136.9" x="-0.8229" y="1" z="-0.9741" /> <scale x="0.1018" y="0.07793" z="0.08314" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="141.4" x="0" y="1" z="0" /> <translate x="15.76" y="0.2146" z="0" /> <rotate angle="335.6" x="0.8086" y="1" z="0.527" /> <scale x="0.1353" y="0.08766" z="0.09001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="245.9" x="0" y="1" z="0" /> <translate x="16.27" y="0.1271" z="0" /> <rotate angle="66.66" x="-0.7792" y="1" z="0.4496" /> <scale x="0.06657" y="0.03866" z="0.05745" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="159.3" x="0" y="1" z="0" /> <translate x="15.53" y="0.09904" z="0" /> <rotate angle="25.52" x="0.4694" y="1" z="0.5" /> <scale x="0.1251" y="0.06788" z="0.09765" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.36" x="0" y="1" z="0" /> <translate x="15.58" y="-0.4905" z="0" /> <rotate angle="251.8" x="0.8647" y="1" z="0.7505" /> <scale x="0.05526" y="0.03911" z="0.03938" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="139.2" x="0" y="1" z="0" /> <translate x="14.95" y="-0.1859" z="0" /> <rotate angle="321.6" x="0.857" y="1" z="0.08412" /> <scale x="0.09307" y="0.09724" z="0.08985" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.67" x="0" y="1" z="0" /> <translate x="16.48" y="0.201" z="0" /> <rotate angle="114.6" x="-0.4221" y="1" z="-0.6872" /> <scale x="0.09137" y="0.1043" z="0.08843" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="231.3" x="0" y="1" z="0" /> <translate x="16.87" y="-0.8375" z="0" /> <rotate angle="117.5" x="-0.3048" y="1" z="0.742" /> <scale x="0.04964" y="0.04553" z="0.07609" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="219.1" x="0" y="1" z="0" /> <translate x="15.69" y="-0.01859" z="0" /> <rotate angle="177.5" x="0.369" y="1" z="0.6277" /> <scale x="0.09301" y="0.08057" z="0.1268" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246.5" x="0" y="1" z="0" /> <translate x="15.25" y="-0.04291" z="0" /> <rotate angle="42.16" x="0.2676" y="1" z="-0.2389" /> <scale x="0.04266" y="0.03663" z="0.04872" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="356.2" x="0" y="1" z="0" /> <translate x="15.86" y="-0.2528" z="0" /> <rotate angle="30.87" x="0.8182" y="1" z="0.9346" /> <scale x="0.136" y="0.0967" z="0.1261" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="331.4" x="0" y="1" z="0" /> <translate x="15.06" y="0.06696" z="0" /> <rotate angle="314.1" x="-0.3294" y="1" z="0.6707" /> <scale x="0.04757" y="0.03561" z="0.05861" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="312.1" x="0" y="1" z="0" /> <translate x="16.05" y="0.2973" z="0" /> <rotate angle="1.364" x="0.9738" y="1" z="-0.4791" /> <scale x="0.1003" y="0.09941" z="0.1279" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="186.4" x="0" y="1" z="0" /> <translate x="16.48" y="-0.1798" z="0" /> <rotate angle="2" x="-0.3739" y="1" z="0.9595" /> <scale x="0.1577" y="0.1029" z="0.1154" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="272.2" x="0" y="1" z="0" /> <translate x="15.19" y="0.02414" z="0" /> <rotate angle="9.733" x="0.002622" y="1" z="0.9353" /> <scale x="0.07395" y="0.07843" z="0.1252" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="35.34" x="0" y="1" z="0" /> <translate x="15.8" y="0.2126" z="0" /> <rotate angle="352.3" x="0.3193" y="1" z="-0.5507" /> <scale x="0.09231" y="0.07199" z="0.09733" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.62" x="0" y="1" z="0" /> <translate x="15.88" y="-0.6393" z="0" /> <rotate angle="32.37" x="0.5212" y="1" z="-0.9393" /> <scale x="0.1177" y="0.07097" z="0.0815" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="3.853" x="0" y="1" z="0" /> <translate x="15.78" y="0.3425" z="0" /> <rotate angle="70.58" x="0.5867" y="1" z="0.4195" /> <scale x="0.05828" y="0.04119" z="0.0499" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="251.8" x="0" y="1" z="0" /> <translate x="16.45" y="-0.9238" z="0" /> <rotate angle="289.8" x="-0.5037" y="1" z="-0.9654" /> <scale x="0.07448" y="0.04723" z="0.04994" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="273.6" x="0" y="1" z="0" /> <translate x="15.16" y="0.67" z="0" /> <rotate angle="102.2" x="0.8016" y="1" z="0.226" /> <scale x="0.08979" y="0.05869" z="0.07202" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="104.3" x="0" y="1" z="0" /> <translate x="15.52" y="-0.03752" z="0" /> <rotate angle="225.7" x="0.4876" y="1" z="-0.8748" /> <scale x="0.06001" y="0.06521" z="0.07001" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="217.3" x="0" y="1" z="0" /> <translate x="16.47" y="0.706" z="0" /> <rotate angle="297.5" x="0.9583" y="1" z="-0.9327" /> <scale x="0.05985" y="0.08337" z="0.07962" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="98.54" x="0" y="1" z="0" /> <translate x="15.88" y="0.396" z="0" /> <rotate angle="147.9" x="0.5555" y="1" z="0.08367" /> <scale x="0.07536" y="0.04983" z="0.066" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.9" x="0" y="1" z="0" /> <translate x="16.64" y="-1.017" z="0" /> <rotate angle="18.25" x="-0.3164" y="1" z="0.4573" /> <scale x="0.03911" y="0.04545" z="0.06379" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="259.6" x="0" y="1" z="0" /> <translate x="16.01" y="0.4045" z="0" /> <rotate angle="74.56" x="-0.3325" y="1" z="0.6347" /> <scale x="0.1245" y="0.08464" z="0.09437" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="308.8" x="0" y="1" z="0" /> <translate x="15.62" y="0.09143" z="0" /> <rotate angle="14.41" x="0.3615" y="1" z="-0.9236" /> <scale x="0.04189" y="0.03426" z="0.05024" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="74.34" x="0" y="1" z="0" /> <translate x="15.78" y="0.965" z="0" /> <rotate angle="56.25" x="-0.3867" y="1" z="-0.8469" /> <scale x="0.08881" y="0.09383" z="0.07779" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="290.6" x="0" y="1" z="0" /> <translate x="16.05" y="0.1864" z="0" /> <rotate angle="231.2" x="0.6998" y="1" z="-0.1858" /> <scale x="0.06464" y="0.08776" z="0.08009" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="124.2" x="0" y="1" z="0" /> <translate x="16.43" y="-0.3459" z="0" /> <rotate angle="181.6" x="0.1899" y="1" z="0.3456" /> <scale x="0.1401" y="0.08561" z="0.1015" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="298.4" x="0" y="1" z="0" /> <translate x="16.16" y="-0.008316" z="0" /> <rotate angle="307" x="-0.2174" y="1" z="-0.679" /> <scale x="0.132" y="0.07024" z="0.1033" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="13.55" x="0" y="1" z="0" /> <translate x="16.31" y="0.6035" z="0" /> <rotate angle="164.5" x="0.471" y="1" z="-0.8562" /> <scale x="0.03875" y="0.03346" z="0.03425" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.8" x="0" y="1" z="0" /> <translate x="16.24" y="-0.3287" z="0" /> <rotate angle="103.8" x="-0.0582" y="1" z="-0.7689" /> <scale x="0.05986" y="0.0638" z="0.06485" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="205.7" x="0" y="1" z="0" /> <translate x="16.78" y="-0.3077" z="0" /> <rotate angle="12.94" x="-0.4437" y="1" z="0.06497" /> <scale x="0.06921" y="0.09234" z="0.08064" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.9954" x="0" y="1" z="0" /> <translate x="16.88" y="-0.04008" z="0" /> <rotate angle="41.9" x="-0.2714" y="1" z="-0.2379" /> <scale x="0.1305" y="0.06182" z="0.08071" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="11.09" x="0" y="1" z="0" /> <translate x="16.82" y="0.02653" z="0" /> <rotate angle="288.3" x="-0.5194" y="1" z="0.9111" /> <scale x="0.09488" y="0.09289" z="0.1077" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="263.3" x="0" y="1" z="0" /> <translate x="16.15" y="-0.4643" z="0" /> <rotate angle="129.2" x="0.4432" y="1" z="0.5692" /> <scale x="0.0519" y="0.03343" z="0.03443" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="77.91" x="0" y="1" z="0" /> <translate x="15.67" y="-0.2061" z="0" /> <rotate angle="259.7" x="0.03886" y="1" z="-0.101" /> <scale x="0.09519" y="0.09769" z="0.1641" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="25.14" x="0" y="1" z="0" /> <translate x="16.4" y="-0.07331" z="0" /> <rotate angle="195.2" x="-0.2109" y="1" z="0.4785" /> <scale x="0.09564" y="0.1001" z="0.142" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="88.25" x="0" y="1" z="0" /> <translate x="16.3" y="0.116" z="0" /> <rotate angle="321.1" x="-0.1115" y="1" z="-0.3182" /> <scale x="0.09949" y="0.0732" z="0.06481" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="53.26" x="0" y="1" z="0" /> <translate x="15.25" y="0.2405" z="0" /> <rotate angle="346.7" x="0.8906" y="1" z="0.7359" /> <scale x="0.08317" y="0.07205" z="0.08344" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="104.1" x="0" y="1" z="0" /> <translate x="14.99" y="0.0565" z="0" /> <rotate angle="340.5" x="-0.4353" y="1" z="0.3578" /> <scale x="0.08582" y="0.09255" z="0.06667" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="262.1" x="0" y="1" z="0" /> <translate x="15.86" y="0.09506" z="0" /> <rotate angle="213" x="0.1962" y="1" z="-0.8044" /> <scale x="0.06082" y="0.05083" z="0.06108" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="201.9" x="0" y="1" z="0" /> <translate x="15.49" y="-0.6636" z="0" /> <rotate angle="309.1" x="0.07034" y="1" z="0.7538" /> <scale x="0.07674" y="0.04289" z="0.04994" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="62.59" x="0" y="1" z="0" /> <translate x="16.7" y="-0.6348" z="0" /> <rotate angle="199" x="-0.8537" y="1" z="0.8096" /> <scale x="0.08584" y="0.07048" z="0.07275" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="92.77" x="0" y="1" z="0" /> <translate x="15.54" y="0.3561" z="0" /> <rotate angle="127" x="0.08331" y="1" z="0.03135" /> <scale x="0.07369" y="0.07246" z="0.05577" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="314.7" x="0" y="1" z="0" /> <translate x="15.98" y="-0.2574" z="0" /> <rotate angle="345.7" x="0.3507" y="1" z="-0.7656" /> <scale x="0.07102" y="0.05032" z="0.0565" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="303.8" x="0" y="1" z="0" /> <translate x="15.72" y="-0.4521" z="0" /> <rotate angle="281.6" x="0.3375" y="1" z="-0.6677" /> <scale x="0.09064" y="0.0555" z="0.08569" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="43.6" x="0" y="1" z="0" /> <translate x="16.41" y="-0.258" z="0" /> <rotate angle="298.5" x="0.9682" y="1" z="-0.6611" /> <scale x="0.1283" y="0.1238" z="0.1007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="72.38" x="0" y="1" z="0" /> <translate x="15.85" y="-0.2095" z="0" /> <rotate angle="34.14" x="-0.7791" y="1" z="-0.3184" /> <scale x="0.07236" y="0.04415" z="0.0496" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="283.9" x="0" y="1" z="0" /> <translate x="16.06" y="0.2425" z="0" /> <rotate angle="30.61" x="0.7262" y="1" z="-0.3503" /> <scale x="0.1642" y="0.08418" z="0.1439" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="227.2" x="0" y="1" z="0" /> <translate x="16.73" y="0.4042" z="0" /> <rotate angle="241.9" x="0.3606" y="1" z="-0.8327" /> <scale x="0.07167" y="0.05009" z="0.08861" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="121.8" x="0" y="1" z="0" /> <translate x="15.45" y="0.09448" z="0" /> <rotate angle="115.9" x="-0.3427" y="1" z="0.8038" /> <scale x="0.07363" y="0.05731" z="0.0645" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.66" x="0" y="1" z="0" /> <translate x="15.13" y="0.1411" z="0" /> <rotate angle="35.82" x="-0.3589" y="1" z="0.7201" /> <scale x="0.1081" y="0.1229" z="0.1097" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="308.9" x="0" y="1" z="0" /> <translate x="16.12" y="-0.3704" z="0" /> <rotate angle="210.9" x="-0.2497" y="1" z="-0.3667" /> <scale x="0.08973" y="0.05381" z="0.05435" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="340.1" x="0" y="1" z="0" /> <translate x="16.23" y="-0.06901" z="0" /> <rotate angle="350.3" x="-0.7759" y="1" z="0.4835" /> <scale x="0.1025" y="0.05507" z="0.06603" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="103.2" x="0" y="1" z="0" /> <translate x="15.11" y="0.5272" z="0" /> <rotate angle="106.3" x="-0.9237" y="1" z="-0.2943" /> <scale x="0.05698" y="0.06118" z="0.07948" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="196.6" x="0" y="1" z="0" /> <translate x="15.51" y="-0.1835" z="0" /> <rotate angle="49.51" x="0.4178" y="1" z="0.9507" /> <scale x="0.1073" y="0.07501" z="0.1121" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="83.38" x="0" y="1" z="0" /> <translate x="15.25" y="-0.2298" z="0" /> <rotate angle="181.8" x="-0.5549" y="1" z="0.816" /> <scale x="0.05019" y="0.03378" z="0.05552" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="196.2" x="0" y="1" z="0" /> <translate x="16.48" y="-0.1249" z="0" /> <rotate angle="184.2" x="0.4746" y="1" z="-0.7556" /> <scale x="0.09458" y="0.07632" z="0.09677" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="94.62" x="0" y="1" z="0" /> <translate x="14.93" y="0.2503" z="0" /> <rotate angle="134.9" x="-0.9987" y="1" z="-0.534" /> <scale x="0.09811" y="0.07203" z="0.0836" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="172" x="0" y="1" z="0" /> <translate x="15.58" y="-0.7668" z="0" /> <rotate angle="79.08" x="0.975" y="1" z="-0.9954" /> <scale x="0.07551" y="0.072" z="0.1201" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="348.9" x="0" y="1" z="0" /> <translate x="16.84" y="1.01" z="0" /> <rotate angle="294.6" x="-0.6602" y="1" z="0.7175" /> <scale x="0.1281" y="0.1184" z="0.1034" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="276.6" x="0" y="1" z="0" /> <translate x="16.27" y="-0.6002" z="0" /> <rotate angle="229.7" x="0.3668" y="1" z="-0.5307" /> <scale x="0.09844" y="0.1015" z="0.1377" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="144.6" x="0" y="1" z="0" /> <translate x="16.33" y="-0.3757" z="0" /> <rotate angle="357.3" x="-0.7165" y="1" z="0.9593" /> <scale x="0.03695" y="0.0413" z="0.06218" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.1" x="0" y="1" z="0" /> <translate x="16.85" y="-0.2318" z="0" /> <rotate angle="23.83" x="-0.7318" y="1" z="0.8112" /> <scale x="0.09129" y="0.06402" z="0.08393" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="20.45" x="0" y="1" z="0" /> <translate x="16.13" y="0.4743" z="0" /> <rotate angle="41.17" x="-0.3841" y="1" z="0.2587" /> <scale x="0.1032" y="0.08403" z="0.0803" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="77.83" x="0" y="1" z="0" /> <translate x="15.61" y="-0.1534" z="0" /> <rotate angle="193.2" x="0.6018" y="1" z="-0.5346" /> <scale x="0.07412" y="0.07032" z="0.1034" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="321.4" x="0" y="1" z="0" /> <translate x="16.62" y="0.04805" z="0" /> <rotate angle="295.7" x="-0.02022" y="1" z="0.2748" /> <scale x="0.06594" y="0.04683" z="0.06196" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178.8" x="0" y="1" z="0" /> <translate x="15.11" y="0.04042" z="0" /> <rotate angle="242.4" x="-0.1613" y="1" z="-0.7658" /> <scale x="0.1624" y="0.1001" z="0.1645" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="355.5" x="0" y="1" z="0" /> <translate x="14.98" y="-0.2702" z="0" /> <rotate angle="10.04" x="0.1756" y="1" z="0.8682" /> <scale x="0.09841" y="0.06576" z="0.09876" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="239.4" x="0" y="1" z="0" /> <translate x="16.82" y="0.1521" z="0" /> <rotate angle="113.2" x="-0.06593" y="1" z="0.08053" /> <scale x="0.09385" y="0.07521" z="0.06483" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="324" x="0" y="1" z="0" /> <translate x="16.31" y="-0.5306" z="0" /> <rotate angle="144" x="0.222" y="1" z="0.6802" /> <scale x="0.07053" y="0.07666" z="0.08316" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="260.4" x="0" y="1" z="0" /> <translate x="16.8" y="0.865" z="0" /> <rotate angle="119.2" x="0.9469" y="1" z="-0.8589" /> <scale x="0.07014" y="0.0763" z="0.1121" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="220.4" x="0" y="1" z="0" /> <translate x="15.35" y="-0.2202" z="0" /> <rotate angle="184.6" x="-0.6591" y="1" z="0.09794" /> <scale x="0.0712" y="0.085" z="0.1097" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="73.25" x="0" y="1" z="0" /> <translate x="16.75" y="-0.1342" z="0" /> <rotate angle="92.18" x="-0.7561" y="1" z="-0.6537" /> <scale x="0.08964" y="0.07626" z="0.1257" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="13.95" x="0" y="1" z="0" /> <translate x="16.63" y="0.08802" z="0" /> <rotate angle="192" x="0.9659" y="1" z="0.8458" /> <scale x="0.0467" y="0.05961" z="0.07558" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209" x="0" y="1" z="0" /> <translate x="15.22" y="0.1026" z="0" /> <rotate angle="242.9" x="-0.7514" y="1" z="0.6117" /> <scale x="0.07563" y="0.1055" z="0.126" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="282.8" x="0" y="1" z="0" /> <translate x="16.78" y="-0.3073" z="0" /> <rotate angle="74.17" x="0.1307" y="1" z="0.6147" /> <scale x="0.1134" y="0.1032" z="0.1369" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353.5" x="0" y="1" z="0" /> <translate x="15.4" y="0.1419" z="0" /> <rotate angle="238" x="0.4828" y="1" z="-0.1656" /> <scale x="0.06869" y="0.04688" z="0.04934" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.17" x="0" y="1" z="0" /> <translate x="15.71" y="0.3526" z="0" /> <rotate angle="331" x="0.3669" y="1" z="-0.7555" /> <scale x="0.03974" y="0.02856" z="0.04601" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="49.36" x="0" y="1" z="0" /> <translate x="16.24" y="0.3403" z="0" /> <rotate angle="317.8" x="-0.1992" y="1" z="-0.3584" /> <scale x="0.05057" y="0.02945" z="0.03642" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="18.14" x="0" y="1" z="0" /> <translate x="16.36" y="-0.5222" z="0" /> <rotate angle="156.1" x="0.05487" y="1" z="-0.001696" /> <scale x="0.0453" y="0.03545" z="0.03435" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="259.7" x="0" y="1" z="0" /> <translate x="15.8" y="-0.1853" z="0" /> <rotate angle="154.9" x="0.3072" y="1" z="-0.04024" /> <scale x="0.06658" y="0.06283" z="0.06914" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="81.78" x="0" y="1" z="0" /> <translate x="16.4" y="0.4358" z="0" /> <rotate angle="13.52" x="0.02259" y="1" z="-0.0191" /> <scale x="0.09818" y="0.08029" z="0.1237" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="283.7" x="0" y="1" z="0" /> <translate x="15.28" y="0.4983" z="0" /> <rotate angle="134.1" x="-0.03473" y="1" z="-0.3281" /> <scale x="0.08022" y="0.08675" z="0.1024" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="253.9" x="0" y="1" z="0" /> <translate x="16.24" y="0.3681" z="0" /> <rotate angle="324.1" x="0.8506" y="1" z="0.09608" /> <scale x="0.07322" y="0.06242" z="0.07822" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="6.997" x="0" y="1" z="0" /> <translate x="16.32" y="0.007073" z="0" /> <rotate angle="178" x="-0.6912" y="1" z="-0.4085" /> <scale x="0.1489" y="0.09219" z="0.0923" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="65.06" x="0" y="1" z="0" /> <translate x="16.58" y="0.6392" z="0" /> <rotate angle="135.8" x="-0.4049" y="1" z="-0.6165" /> <scale x="0.1142" y="0.08973" z="0.08863" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="293.7" x="0" y="1" z="0" /> <translate x="15.54" y="-0.1398" z="0" /> <rotate angle="223" x="-0.807" y="1" z="-0.001255" /> <scale x="0.09328" y="0.06422" z="0.0555" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="88.35" x="0" y="1" z="0" /> <translate x="16.46" y="-0.3499" z="0" /> <rotate angle="54.75" x="0.901" y="1" z="-0.8431" /> <scale x="0.1345" y="0.08298" z="0.121" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="234.3" x="0" y="1" z="0" /> <translate x="15.67" y="-0.1587" z="0" /> <rotate angle="188.8" x="0.9873" y="1" z="0.5243" /> <scale x="0.03804" y="0.03715" z="0.03862" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="316.2" x="0" y="1" z="0" /> <translate x="15.81" y="0.04191" z="0" /> <rotate angle="101.8" x="0.2738" y="1" z="0.8179" /> <scale x="0.086" y="0.07929" z="0.08062" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.2" x="0" y="1" z="0" /> <translate x="16.44" y="0.09235" z="0" /> <rotate angle="279.6" x="-0.127" y="1" z="-0.8287" /> <scale x="0.04252" y="0.04013" z="0.03024" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="229.8" x="0" y="1" z="0" /> <translate x="16.86" y="-0.128" z="0" /> <rotate angle="171.8" x="-0.8518" y="1" z="-0.2552" /> <scale x="0.06455" y="0.08679" z="0.09456" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="0.01798" x="0" y="1" z="0" /> <translate x="15.17" y="0.1349" z="0" /> <rotate angle="16.05" x="0.8825" y="1" z="0.2534" /> <scale x="0.07339" y="0.06601" z="0.09252" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="198.1" x="0" y="1" z="0" /> <translate x="14.97" y="0.3281" z="0" /> <rotate angle="36.57" x="0.7521" y="1" z="0.6204" /> <scale x="0.06931" y="0.049" z="0.05093" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="349" x="0" y="1" z="0" /> <translate x="16.26" y="-0.09525" z="0" /> <rotate angle="311.7" x="0.07788" y="1" z="0.5946" /> <scale x="0.09868" y="0.04959" z="0.07678" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.6" x="0" y="1" z="0" /> <translate x="15.49" y="0.08523" z="0" /> <rotate angle="67.63" x="0.1247" y="1" z="-0.1668" /> <scale x="0.07697" y="0.07038" z="0.07863" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="204.7" x="0" y="1" z="0" /> <translate x="16.7" y="-0.02324" z="0" /> <rotate angle="347.6" x="0.8154" y="1" z="0.0901" /> <scale x="0.05172" y="0.06719" z="0.09013" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="37.24" x="0" y="1" z="0" /> <translate x="16.75" y="0.3163" z="0" /> <rotate angle="124.6" x="-0.3107" y="1" z="0.602" /> <scale x="0.04096" y="0.04262" z="0.04695" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="147.8" x="0" y="1" z="0" /> <translate x="15.23" y="-0.09425" z="0" /> <rotate angle="105.1" x="-0.4894" y="1" z="0.7963" /> <scale x="0.09274" y="0.05893" z="0.09182" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="359.9" x="0" y="1" z="0" /> <translate x="15.88" y="0.2856" z="0" /> <rotate angle="324.2" x="0.735" y="1" z="0.86" /> <scale x="0.1184" y="0.08506" z="0.1047" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="332.6" x="0" y="1" z="0" /> <translate x="15.39" y="-0.2291" z="0" /> <rotate angle="88.43" x="0.4558" y="1" z="0.5504" /> <scale x="0.04738" y="0.03561" z="0.03842" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="52.91" x="0" y="1" z="0" /> <translate x="15.55" y="-0.1275" z="0" /> <rotate angle="25.28" x="-0.136" y="1" z="0.943" /> <scale x="0.07724" y="0.07979" z="0.1278" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="351" x="0" y="1" z="0" /> <translate x="16.31" y="0.2537" z="0" /> <rotate angle="174.7" x="-0.9926" y="1" z="-0.8174" /> <scale x="0.1185" y="0.08435" z="0.07933" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="185.4" x="0" y="1" z="0" /> <translate x="16.69" y="-0.3342" z="0" /> <rotate angle="19.66" x="-0.5223" y="1" z="-0.06652" /> <scale x="0.05541" y="0.04994" z="0.06688" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="170.8" x="0" y="1" z="0" /> <translate x="16.73" y="0.2532" z="0" /> <rotate angle="180" x="0.3694" y="1" z="-0.9996" /> <scale x="0.1108" y="0.07027" z="0.1158" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.2" x="0" y="1" z="0" /> <translate x="15.55" y="-0.3467" z="0" /> <rotate angle="205.7" x="-0.903" y="1" z="0.1667" /> <scale x="0.1128" y="0.07573" z="0.1099" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.2" x="0" y="1" z="0" /> <translate x="16.19" y="0.231" z="0" /> <rotate angle="97.65" x="0.2653" y="1" z="0.7784" /> <scale x="0.1162" y="0.06381" z="0.0895" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="131.4" x="0" y="1" z="0" /> <translate x="16.47" y="0.2653" z="0" /> <rotate angle="346.7" x="-0.4627" y="1" z="0.8758" /> <scale x="0.1098" y="0.07916" z="0.1096" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="57.85" x="0" y="1" z="0" /> <translate x="16.05" y="0.02601" z="0" /> <rotate angle="249.2" x="-0.6817" y="1" z="-0.3003" /> <scale x="0.04463" y="0.04246" z="0.06534" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="347.8" x="0" y="1" z="0" /> <translate x="16.09" y="0.589" z="0" /> <rotate angle="113.1" x="0.618" y="1" z="0.387" /> <scale x="0.03688" y="0.04696" z="0.06003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="120.5" x="0" y="1" z="0" /> <translate x="16.28" y="-1.315" z="0" /> <rotate angle="26.84" x="-0.8733" y="1" z="0.5885" /> <scale x="0.1116" y="0.09042" z="0.09102" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="356.6" x="0" y="1" z="0" /> <translate x="16.52" y="0.2608" z="0" /> <rotate angle="259.7" x="-0.5361" y="1" z="0.8694" /> <scale x="0.06205" y="0.04058" z="0.05228" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="202.8" x="0" y="1" z="0" /> <translate x="16.12" y="-0.2932" z="0" /> <rotate angle="78.27" x="0.3989" y="1" z="0.4196" /> <scale x="0.07396" y="0.06962" z="0.05688" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="177.1" x="0" y="1" z="0" /> <translate x="16.41" y="-0.2331" z="0" /> <rotate angle="325.7" x="-0.3154" y="1" z="-0.6128" /> <scale x="0.06015" y="0.05059" z="0.05365" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="42.76" x="0" y="1" z="0" /> <translate x="15.85" y="-0.04609" z="0" /> <rotate angle="47.24" x="-0.5133" y="1" z="0.916" /> <scale x="0.04466" y="0.03035" z="0.04557" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="16.91" x="0" y="1" z="0" /> <translate x="15.91" y="0.257" z="0" /> <rotate angle="330.5" x="0.07765" y="1" z="-0.7232" /> <scale x="0.04673" y="0.04366" z="0.06021" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12.5" x="0" y="1" z="0" /> <translate x="16.04" y="-0.5352" z="0" /> <rotate angle="0.9244" x="-0.613" y="1" z="-0.01977" /> <scale x="0.1012" y="0.1042" z="0.1366" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="81.71" x="0" y="1" z="0" /> <translate x="15.11" y="-0.1148" z="0" /> <rotate angle="36.29" x="-0.04872" y="1" z="0.5652" /> <scale x="0.1239" y="0.0586" z="0.08105" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="273.1" x="0" y="1" z="0" /> <translate x="15.53" y="-0.162" z="0" /> <rotate angle="328" x="0.6057" y="1" z="0.4763" /> <scale x="0.07094" y="0.05644" z="0.05161" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="30.64" x="0" y="1" z="0" /> <translate x="16.01" y="0.5152" z="0" /> <rotate angle="159.5" x="0.457" y="1" z="0.1196" /> <scale x="0.04284" y="0.04538" z="0.0561" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="151.6" x="0" y="1" z="0" /> <translate x="16.65" y="0.6176" z="0" /> <rotate angle="72.66" x="0.1328" y="1" z="0.4042" /> <scale x="0.05972" y="0.03691" z="0.06906" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="29.33" x="0" y="1" z="0" /> <translate x="15.08" y="-0.4787" z="0" /> <rotate angle="62.23" x="0.2266" y="1" z="-0.4673" /> <scale x="0.05201" y="0.05625" z="0.06263" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="12" x="0" y="1" z="0" /> <translate x="14.92" y="-0.009488" z="0" /> <rotate angle="275.9" x="-0.6806" y="1" z="0.9214" /> <scale x="0.1433" y="0.07783" z="0.1277" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="319.9" x="0" y="1" z="0" /> <translate x="15" y="0.03717" z="0" /> <rotate angle="338.5" x="-0.104" y="1" z="0.4821" /> <scale x="0.0584" y="0.04595" z="0.0927" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="241.4" x="0" y="1" z="0" /> <translate x="16.89" y="0.5633" z="0" /> <rotate angle="330.1" x="0.5628" y="1" z="0.06214" /> <scale x="0.06585" y="0.0562" z="0.0842" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="121.6" x="0" y="1" z="0" /> <translate x="16.86" y="-0.04854" z="0" /> <rotate angle="318.1" x="-0.02317" y="1" z="0.4701" /> <scale x="0.06411" y="0.05124" z="0.06239" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="183.1" x="0" y="1" z="0" /> <translate x="16.71" y="-0.9058" z="0" /> <rotate angle="287.2" x="0.3647" y="1" z="-0.123" /> <scale x="0.1012" y="0.1148" z="0.1394" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="50.05" x="0" y="1" z="0" /> <translate x="15.1" y="-0.3088" z="0" /> <rotate angle="324.5" x="0.8371" y="1" z="-0.9796" /> <scale x="0.11" y="0.1045" z="0.1254" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="265.3" x="0" y="1" z="0" /> <translate x="15.48" y="0.3829" z="0" /> <rotate angle="221.4" x="-0.9048" y="1" z="-0.8321" /> <scale x="0.09231" y="0.09352" z="0.09012" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209" x="0" y="1" z="0" /> <translate x="15.21" y="0.7172" z="0" /> <rotate angle="314.6" x="-0.7906" y="1" z="-0.9231" /> <scale x="0.1154" y="0.1085" z="0.1214" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="245.1" x="0" y="1" z="0" /> <translate x="15.5" y="0.03982" z="0" /> <rotate angle="341.5" x="-0.2325" y="1" z="-0.1027" /> <scale x="0.1048" y="0.07356" z="0.0802" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="186.7" x="0" y="1" z="0" /> <translate x="14.97" y="-0.4661" z="0" /> <rotate angle="136.5" x="-0.8299" y="1" z="0.8408" /> <scale x="0.06192" y="0.04309" z="0.07" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.4" x="0" y="1" z="0" /> <translate x="16.82" y="-0.1267" z="0" /> <rotate angle="315.6" x="-0.7272" y="1" z="-0.4122" /> <scale x="0.0905" y="0.07973" z="0.1175" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="33.74" x="0" y="1" z="0" /> <translate x="15.93" y="-0.04645" z="0" /> <rotate angle="153.3" x="0.1376" y="1" z="-0.3408" /> <scale x="0.1272" y="0.06761" z="0.1007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="65.48" x="0" y="1" z="0" /> <translate x="15.48" y="0.2798" z="0" /> <rotate angle="68.16" x="0.844" y="1" z="-0.7782" /> <scale x="0.1221" y="0.1201" z="0.08702" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="209.8" x="0" y="1" z="0" /> <translate x="15.25" y="0.2644" z="0" /> <rotate angle="357" x="0.5703" y="1" z="0.04195" /> <scale x="0.1228" y="0.07174" z="0.09801" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="116.5" x="0" y="1" z="0" /> <translate x="15.53" y="0.2976" z="0" /> <rotate angle="306.8" x="0.9142" y="1" z="0.3616" /> <scale x="0.03623" y="0.04059" z="0.03974" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="104.9" x="0" y="1" z="0" /> <translate x="15.77" y="0.1851" z="0" /> <rotate angle="127.3" x="0.2503" y="1" z="-0.09257" /> <scale x="0.05165" y="0.06724" z="0.07143" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="114.5" x="0" y="1" z="0" /> <translate x="15.67" y="0.1738" z="0" /> <rotate angle="309.6" x="0.6141" y="1" z="0.7277" /> <scale x="0.07057" y="0.05967" z="0.07823" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="168.7" x="0" y="1" z="0" /> <translate x="16.8" y="0.6322" z="0" /> <rotate angle="218.8" x="-0.8891" y="1" z="0.2969" /> <scale x="0.07187" y="0.09416" z="0.09004" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="237.3" x="0" y="1" z="0" /> <translate x="15.61" y="0.2432" z="0" /> <rotate angle="107.3" x="0.05256" y="1" z="-0.3682" /> <scale x="0.0824" y="0.06761" z="0.04912" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="118" x="0" y="1" z="0" /> <translate x="16.03" y="0.3643" z="0" /> <rotate angle="66.02" x="0.9498" y="1" z="-0.806" /> <scale x="0.09157" y="0.07418" z="0.05894" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="91.82" x="0" y="1" z="0" /> <translate x="16.89" y="-0.517" z="0" /> <rotate angle="90.75" x="0.5505" y="1" z="-0.4942" /> <scale x="0.09294" y="0.08659" z="0.1472" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="153" x="0" y="1" z="0" /> <translate x="16.78" y="-0.1992" z="0" /> <rotate angle="44.19" x="-0.3653" y="1" z="-0.6376" /> <scale x="0.1569" y="0.1239" z="0.1287" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="101.5" x="0" y="1" z="0" /> <translate x="15.2" y="-0.3113" z="0" /> <rotate angle="289.4" x="0.01535" y="1" z="0.9632" /> <scale x="0.1172" y="0.06114" z="0.1195" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="36.19" x="0" y="1" z="0" /> <translate x="14.97" y="0.1448" z="0" /> <rotate angle="257.1" x="0.1486" y="1" z="-0.4621" /> <scale x="0.1174" y="0.07071" z="0.1303" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="138.6" x="0" y="1" z="0" /> <translate x="16.86" y="0.1314" z="0" /> <rotate angle="248.5" x="0.06905" y="1" z="-0.5723" /> <scale x="0.06937" y="0.07314" z="0.09816" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="244.7" x="0" y="1" z="0" /> <translate x="15.91" y="-0.5014" z="0" /> <rotate angle="124.6" x="-0.8854" y="1" z="0.5739" /> <scale x="0.1084" y="0.1101" z="0.1005" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="80" x="0" y="1" z="0" /> <translate x="16.56" y="-0.8891" z="0" /> <rotate angle="264.8" x="0.6227" y="1" z="-0.1281" /> <scale x="0.1122" y="0.08252" z="0.07612" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="282.6" x="0" y="1" z="0" /> <translate x="15.54" y="0.3445" z="0" /> <rotate angle="269.8" x="-0.2077" y="1" z="-0.7044" /> <scale x="0.04273" y="0.0451" z="0.05648" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="187" x="0" y="1" z="0" /> <translate x="15.07" y="0.235" z="0" /> <rotate angle="190.6" x="-0.2283" y="1" z="0.3908" /> <scale x="0.1289" y="0.06931" z="0.09728" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="13.18" x="0" y="1" z="0" /> <translate x="16.41" y="-0.1297" z="0" /> <rotate angle="55.87" x="-0.9756" y="1" z="-0.2537" /> <scale x="0.03675" y="0.03117" z="0.04608" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.18" x="0" y="1" z="0" /> <translate x="14.95" y="-0.2142" z="0" /> <rotate angle="148.7" x="-0.1511" y="1" z="0.232" /> <scale x="0.12" y="0.0798" z="0.09883" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="61.92" x="0" y="1" z="0" /> <translate x="16.11" y="-0.4551" z="0" /> <rotate angle="322.7" x="0.3016" y="1" z="0.2043" /> <scale x="0.1314" y="0.09443" z="0.08278" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="130.1" x="0" y="1" z="0" /> <translate x="15.07" y="-0.525" z="0" /> <rotate angle="323.3" x="-0.02954" y="1" z="-0.3454" /> <scale x="0.06229" y="0.03933" z="0.04697" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="144.3" x="0" y="1" z="0" /> <translate x="15.89" y="-0.4143" z="0" /> <rotate angle="126.7" x="-0.753" y="1" z="0.9531" /> <scale x="0.05029" y="0.03863" z="0.05472" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="103.8" x="0" y="1" z="0" /> <translate x="16.59" y="-0.363" z="0" /> <rotate angle="204.9" x="-0.4524" y="1" z="0.1588" /> <scale x="0.1397" y="0.08764" z="0.1236" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="353.9" x="0" y="1" z="0" /> <translate x="16.07" y="-0.3067" z="0" /> <rotate angle="221.7" x="0.9742" y="1" z="-0.6551" /> <scale x="0.07615" y="0.04008" z="0.06195" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="342.2" x="0" y="1" z="0" /> <translate x="16.19" y="-0.226" z="0" /> <rotate angle="236.5" x="0.7806" y="1" z="-0.9073" /> <scale x="0.03957" y="0.02907" z="0.05441" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="157.6" x="0" y="1" z="0" /> <translate x="16.61" y="0.204" z="0" /> <rotate angle="14.8" x="0.1394" y="1" z="0.2889" /> <scale x="0.1165" y="0.06563" z="0.07966" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="15.38" x="0" y="1" z="0" /> <translate x="15.16" y="0.2459" z="0" /> <rotate angle="198.7" x="0.2371" y="1" z="0.2811" /> <scale x="0.0882" y="0.05066" z="0.1007" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="135.7" x="0" y="1" z="0" /> <translate x="16.09" y="-0.444" z="0" /> <rotate angle="320.8" x="-0.8456" y="1" z="-0.1156" /> <scale x="0.06312" y="0.06474" z="0.06365" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="264" x="0" y="1" z="0" /> <translate x="15.73" y="0.3624" z="0" /> <rotate angle="297.9" x="-0.5647" y="1" z="0.9013" /> <scale x="0.03459" y="0.03221" z="0.03583" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="246" x="0" y="1" z="0" /> <translate x="15.36" y="-0.4065" z="0" /> <rotate angle="182.8" x="0.6804" y="1" z="-0.8248" /> <scale x="0.06788" y="0.03585" z="0.06056" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="50.1" x="0" y="1" z="0" /> <translate x="16.02" y="0.2209" z="0" /> <rotate angle="191.7" x="-0.7092" y="1" z="0.2891" /> <scale x="0.05336" y="0.04569" z="0.07292" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="58.18" x="0" y="1" z="0" /> <translate x="14.9" y="-0.0438" z="0" /> <rotate angle="39.22" x="0.04884" y="1" z="0.6132" /> <scale x="0.07082" y="0.0554" z="0.1003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="126.7" x="0" y="1" z="0" /> <translate x="16.22" y="0.3435" z="0" /> <rotate angle="339.6" x="0.9193" y="1" z="0.3529" /> <scale x="0.07042" y="0.04066" z="0.08251" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="164.9" x="0" y="1" z="0" /> <translate x="16.14" y="0.2485" z="0" /> <rotate angle="253.5" x="-0.8297" y="1" z="0.2275" /> <scale x="0.07585" y="0.05707" z="0.0738" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="17.6" x="0" y="1" z="0" /> <translate x="16.46" y="-0.6889" z="0" /> <rotate angle="42.1" x="0.339" y="1" z="-0.2308" /> <scale x="0.05812" y="0.05658" z="0.06882" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="355.9" x="0" y="1" z="0" /> <translate x="15.36" y="-0.2938" z="0" /> <rotate angle="224.7" x="-0.4914" y="1" z="-0.5823" /> <scale x="0.09212" y="0.06534" z="0.09955" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="234.3" x="0" y="1" z="0" /> <translate x="16" y="-0.2633" z="0" /> <rotate angle="106.5" x="0.2433" y="1" z="-0.8835" /> <scale x="0.05224" y="0.05277" z="0.05178" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="128.1" x="0" y="1" z="0" /> <translate x="16.74" y="0.1842" z="0" /> <rotate angle="219.7" x="-0.9534" y="1" z="0.4424" /> <scale x="0.05954" y="0.04404" z="0.07204" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="197.3" x="0" y="1" z="0" /> <translate x="16.16" y="0.04212" z="0" /> <rotate angle="133.6" x="-0.9574" y="1" z="-0.2771" /> <scale x="0.0664" y="0.06151" z="0.07614" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="273.6" x="0" y="1" z="0" /> <translate x="15.72" y="-0.3936" z="0" /> <rotate angle="188" x="-0.3176" y="1" z="0.08927" /> <scale x="0.06567" y="0.07112" z="0.07759" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="219.5" x="0" y="1" z="0" /> <translate x="16.56" y="-0.354" z="0" /> <rotate angle="278.6" x="-0.8051" y="1" z="0.8552" /> <scale x="0.1065" y="0.09689" z="0.1197" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="162.3" x="0" y="1" z="0" /> <translate x="15.44" y="-0.003759" z="0" /> <rotate angle="261.5" x="0.06719" y="1" z="0.561" /> <scale x="0.0702" y="0.08334" z="0.112" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="75.17" x="0" y="1" z="0" /> <translate x="15.85" y="-0.2159" z="0" /> <rotate angle="202.1" x="-0.9626" y="1" z="-0.3605" /> <scale x="0.0782" y="0.08747" z="0.1134" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="262.4" x="0" y="1" z="0" /> <translate x="15.95" y="-0.08741" z="0" /> <rotate angle="268.5" x="0.6563" y="1" z="-0.4942" /> <scale x="0.1354" y="0.1092" z="0.1112" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="340.1" x="0" y="1" z="0" /> <translate x="15.11" y="-0.4394" z="0" /> <rotate angle="19.22" x="-0.3293" y="1" z="0.4055" /> <scale x="0.06021" y="0.07693" z="0.09231" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="78.83" x="0" y="1" z="0" /> <translate x="15.27" y="-0.1345" z="0" /> <rotate angle="17.37" x="-0.6007" y="1" z="-0.5846" /> <scale x="0.07212" y="0.06105" z="0.1065" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="178.5" x="0" y="1" z="0" /> <translate x="16.18" y="0.3229" z="0" /> <rotate angle="42.96" x="0.1954" y="1" z="-0.8159" /> <scale x="0.106" y="0.06635" z="0.06389" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="274" x="0" y="1" z="0" /> <translate x="16.31" y="-0.01646" z="0" /> <rotate angle="104.4" x="0.6303" y="1" z="-0.7398" /> <scale x="0.1164" y="0.08372" z="0.1246" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="176.8" x="0" y="1" z="0" /> <translate x="15.72" y="0.8955" z="0" /> <rotate angle="154" x="-0.243" y="1" z="-0.1865" /> <scale x="0.107" y="0.07363" z="0.08078" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="263.6" x="0" y="1" z="0" /> <translate x="15.59" y="-0.1648" z="0" /> <rotate angle="340.7" x="-0.8504" y="1" z="-0.7768" /> <scale x="0.03877" y="0.03566" z="0.03648" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="87.4" x="0" y="1" z="0" /> <translate x="15.32" y="-0.03067" z="0" /> <rotate angle="318.4" x="0.7994" y="1" z="-0.1095" /> <scale x="0.0405" y="0.05002" z="0.04495" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="279.3" x="0" y="1" z="0" /> <translate x="16.4" y="-0.3019" z="0" /> <rotate angle="317.7" x="0.5375" y="1" z="-0.01648" /> <scale x="0.07037" y="0.08054" z="0.1003" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="221.2" x="0" y="1" z="0" /> <translate x="15.46" y="-0.3488" z="0" /> <rotate angle="80.36" x="0.4528" y="1" z="0.7899" /> <scale x="0.04869" y="0.05134" z="0.05382" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="45.69" x="0" y="1" z="0" /> <translate x="16.86" y="-0.2262" z="0" /> <rotate angle="220.5" x="0.2575" y="1" z="-0.9863" /> <scale x="0.1259" y="0.09486" z="0.1219" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="193.3" x="0" y="1" z="0" /> <translate x="15.02" y="0.2928" z="0" /> <rotate angle="294.7" x="-0.6154" y="1" z="-0.8776" /> <scale x="0.1057" y="0.104" z="0.08931" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="107.8" x="0" y="1" z="0" /> <translate x="16.26" y="-0.2438" z="0" /> <rotate angle="344.8" x="-0.6163" y="1" z="0.3095" /> <scale x="0.05444" y="0.05197" z="0.05878" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="232.7" x="0" y="1" z="0" /> <translate x="15.06" y="-0.1571" z="0" /> <rotate angle="22.89" x="0.3103" y="1" z="0.918" /> <scale x="0.1292" y="0.09892" z="0.0831" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="7" stacks="5"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="260.5" x="0" y="1" z="0" /> <translate x="14.94" y="-0.0833" z="0" /> <rotate angle="93.62" x="0.4856" y="1" z="-0.3094" /> <scale x="0.05473" y="0.05108" z="0.05283" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="6" stacks="4"> <texture file="../textures/rock.png" /> </model> </models> </group>
        <group> <transform> <rotate angle="134.9" x="0" y="1" z="0" /> <translate x="15.07" y="-0.1425" z="0" /> <rotate angle="104" x="0.3055" y="1" z="-0.5128" /> <scale x="0.07493" y="0.03937" z="0.06579" /> </transform>
            <models> <model primitive="sphere" radius="1" slices="5" stacks="3"> <texture file="../textures/rock.png" /> </model> </models> </group>
    </group>
    <group> <!-- the comet: a Bezier-patch model on an inclined Catmull-Rom orbit, aligned -->
        <transform>
            <translate time="103.9" align="true">
                <point x="7.069" y="3.296" z="0" />
                <point x="5.275" y="2.46" z="7.106" />
                <point x="0.1675" y="0.07809" z="13.13" />
                <point x="-7.477" y="-3.487" z="17.15" />
                <point x="-16.49" y="-7.692" z="18.57" />
                <point x="-25.51" y="-11.9" z="17.15" />
                <point x="-33.16" y="-15.46" z="13.13" />
                <point x="-38.27" y="-17.84" z="7.106" />
                <point x="-40.06" y="-18.68" z="2.274e-15" />
                <point x="-38.27" y="-17.84" z="-7.106" />
                <point x="-33.16" y="-15.46" z="-13.13" />
                <point x="-25.51" y="-11.9" z="-17.15" />
                <point x="-16.49" y="-7.692" z="-18.57" />
                <point x="-7.477" y="-3.487" z="-17.15" />
                <point x="0.1675" y="0.07809" z="-13.13" />
                <point x="5.275" y="2.46" z="-7.106" />
            </translate>
            <scale x="0.8" y="0.8" z="0.8" />
        </transform>
        <models>
            <model primitive="patch" file="comet.patch" tessellation="8">
                <texture file="../textures/comet.png" />
                <color> <diffuse R="255" G="255" B="255" /> <emissive R="60" G="80" B="100" /> </color>
            </model>
        </models>
    </group>
</world>
